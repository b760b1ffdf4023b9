// What more than one command prints of a study's outcome.
#pragma once

#include <cstddef>

#include "study/sweep/sweep.h"

namespace ppcbed {

// "ppcbed sweep-merge: N rows from K shards", the merged sweep.csv and its heat maps.
void PrintMergeOutcome(const MergeOutcome& merged, size_t shards);

}  // namespace ppcbed

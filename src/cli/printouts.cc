#include "cli/printouts.h"

#include <iostream>

namespace ppcbed {

void PrintMergeOutcome(const MergeOutcome& merged, size_t shards) {
  std::cout << "ppcbed sweep-merge: " << merged.rows << " rows from " << shards << " shards\n  " << merged.csv_path
            << "\n";
  for (const auto& m : merged.heat_maps) std::cout << "  " << m << "\n";
}

}  // namespace ppcbed

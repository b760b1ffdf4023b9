// `ppcbed sweep-merge SHARD… --out DIR`: joins the shards of a sweep (`sweep --shard i/N`).
#pragma once

#include <string>
#include <vector>

namespace ppcbed {

// Checks that the shards describe the same sweep and that no index is missing or duplicated,
// then writes sweep.csv (sorted), sweep.json and the heat maps into `out_dir`. Throws
// InputError naming the shard, file or index at fault.
int MergeSweeps(const std::vector<std::string>& shard_dirs, const std::string& out_dir, bool force);

}  // namespace ppcbed

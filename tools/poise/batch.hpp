// `poise batch`: cleans every motion file of a folder, one child `poise clean` process per
// clip, so that a crash in one clip never takes the others down.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace poise_cli {

// Says whether `options` are valid options of `poise clean` that batch may pass to every
// clip (no input, no --report, no -o: batch sets those per clip). Supplied by main.cpp,
// which owns the clean option parser.
using CleanOptionsCheck = std::function<bool(const std::vector<std::string>& options)>;

// argv as given to main, argv[1] == "batch". Returns the process exit code (see kBatchUsage).
int runBatch(int argc, char** argv, const CleanOptionsCheck& valid_clean_options);

extern const char* const kBatchUsage;

}  // namespace poise_cli

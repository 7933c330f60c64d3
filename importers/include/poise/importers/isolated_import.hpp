// Reading a file in a child process, poise-import-worker (importers/worker/), so that a third-
// party reader that crashes, hangs or runs out of memory on a hostile file takes down the
// child only. The scene comes back over a socket (scene_wire.hpp) and equals readScene's.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "poise/importers/source_scene.hpp"

namespace poise {

enum class ImportIsolation { ChildProcess, InProcess };

// readScene / readSceneFromMemory run by the worker. Throw what those throw (the worker's
// poise::Error, with its code and message), and ImportFailed when the worker crashed, ended
// without a reply, sent a malformed one or took longer than the time limit (120 s;
// POISE_IMPORT_TIMEOUT_S overrides), and Unavailable when the worker cannot be found or
// started. Thread-safe: each call has its own child.
SourceScene readSceneIsolated(const std::string& path);
SourceScene readSceneFromMemoryIsolated(const void* data, size_t size, const std::string& format_hint);

// The file read as `isolation` says: the one place that chooses.
SourceScene readScene(const std::string& path, ImportIsolation isolation);
SourceScene readSceneFromMemory(const void* data, size_t size, const std::string& format_hint,
                                ImportIsolation isolation);

// Where the worker is looked for, in order: $POISE_IMPORT_WORKER alone when it is set, else
// beside the library (or program) holding this code, then the installed libexec folder.
std::vector<std::string> importWorkerCandidates();

}  // namespace poise

// offline/io/regular_file.h — the one check every input path passes before it is opened, and the names of
// the special files the output paths refuse (docs/robustness.md, "Limits"). A FIFO with no writer blocks
// open() for ever (before a model's importer child and its time limit exist), a device reads without end
// and a directory reads as nothing: each is refused by name instead.
#pragma once

#include <filesystem>
#include <string>

namespace charcoal::io {

// "a FIFO", "a character device", "a block device", "a socket", "a directory"; nullptr for a regular file,
// a missing path and anything else.
const char* specialFileKind(std::filesystem::file_type type);

// Throws charcoal::Error "<subject> does not exist" or "<subject> is not a regular file (it is a FIFO),
// expected <expected>" unless `path` (symlinks followed) is a regular file. `subject` names the file as the
// caller's messages do ("input 'shot.exr'", "preset file 'warm.json'").
void requireRegularFile(const std::filesystem::path& path, const std::string& subject,
                        const std::string& expected);

} // namespace charcoal::io

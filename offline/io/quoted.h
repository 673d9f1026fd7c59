// offline/io/quoted.h — a path as every message of the offline layer quotes it: 'renders/shot.0001.exr'.
#pragma once

#include <filesystem>
#include <string>

namespace charcoal::io {

std::string quoted(const std::filesystem::path& path);

} // namespace charcoal::io

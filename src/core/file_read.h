// Reading a whole file into memory in one call, with an InputError that names the file.
#pragma once

#include <filesystem>
#include <string>

namespace nvh {

// The file's bytes. Throws InputError(path, failure) when it cannot be opened, e.g. failure =
// "cannot open JSON file for reading".
std::string ReadWholeFile(const std::filesystem::path& path, const std::string& failure);

}  // namespace nvh

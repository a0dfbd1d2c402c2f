#pragma once
// Writing a file so that it is either completely the new content or untouched: the text goes to a
// temporary file in the same folder, is flushed to disk, and replaces the target in one rename.

#include <string>

namespace wirecal::session {

// False with `error` (naming the file and the reason) when the file cannot be written; the target is
// then unchanged.
bool writeFileAtomic(const std::string& path, const std::string& content, std::string* error);

}  // namespace wirecal::session

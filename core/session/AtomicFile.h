#pragma once
// Writing a file so that it is either completely the new content or untouched: the text goes to a
// temporary file in the same folder, is flushed to disk, and replaces the target in one rename.

#include <string>

namespace wirecal::session {

// Empty when `path` may be replaced by a new file: it does not exist yet (in a folder that does), or
// it is a regular file (or a link to one). Else why not ("it is a named pipe, not a file"): renaming
// a new file over a device, a pipe or a folder would destroy it instead of writing into it.
std::string notReplaceableReason(const std::string& path);
// The same as the error every writer gives: "cannot write PATH: why", or empty.
std::string cannotReplaceMessage(const std::string& path);

// False with `error` (naming the file and the reason) when the file cannot be written (also when it is
// not a regular file, see above); the target is then unchanged.
bool writeFileAtomic(const std::string& path, const std::string& content, std::string* error);

}  // namespace wirecal::session

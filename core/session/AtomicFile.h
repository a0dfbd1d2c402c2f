#pragma once
// Writing a file so that it is either completely the new content or untouched: the text goes to a
// temporary file in the same folder, is flushed to disk, and replaces the target in one rename. Every
// output of the command line and the wizard goes through writeFileAtomic.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace wirecal::session {

// Empty when `path` may be replaced by a new file: it does not exist yet (in a folder that does), or
// it is a regular file (or a link to one). Else why not ("it is a named pipe, not a file"): renaming
// a new file over a device, a pipe or a folder would destroy it instead of writing into it.
std::string notReplaceableReason(const std::string& path);
// A file an output must not replace, and what it is to the user ("the input", "the session database").
struct ProtectedFile {
  std::string path;
  std::string role;
};

// Empty when `path` may be written as an output; else the error every writer gives, "cannot write PATH:
// why": it is not replaceable (above), or it is the same file as one of `inputs` ("it is the same file
// as the input IN, which it would replace; ..."). Files are compared as files (device and inode, links
// followed), not by name: "./a.csv", a hard link or a symbolic link to it are the same file. Inputs
// that do not exist or are no file (a database URI) match nothing.
std::string cannotReplaceMessage(const std::string& path, const std::vector<ProtectedFile>& inputs = {});

// False with `error` ("cannot write PATH: the operating system's reason; ...") when the file cannot be
// written: not replaceable (above), or any step fails (creating the temporary file, each write, the
// flush, the sync to disk, the rename), as on a full disk. The target is then unchanged and no
// temporary file is left.
bool writeFileAtomic(const std::string& path, std::string_view content, std::string* error);

}  // namespace wirecal::session

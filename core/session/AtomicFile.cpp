#include "session/AtomicFile.h"

#include <QSaveFile>
#include <cerrno>
#include <cstring>
#include <filesystem>

#ifdef Q_OS_UNIX
#include <unistd.h>
#endif

namespace wirecal::session {

std::string notReplaceableReason(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);  // follows links
  switch (st.type()) {
    case fs::file_type::not_found: {
      const fs::path parent = fs::path(path).parent_path();
      if (!parent.empty() && !fs::is_directory(parent, ec))
        return "the folder " + parent.string() + " does not exist";
      return {};
    }
    case fs::file_type::regular:
      return {};
    case fs::file_type::directory:
      return "it is a folder, not a file";
    case fs::file_type::fifo:
      return "it is a named pipe, not a file";
    case fs::file_type::block:
    case fs::file_type::character:
      return "it is a device, not a file";
    case fs::file_type::socket:
      return "it is a socket, not a file";
    default:
      return ec ? ec.message() : "it is not a regular file";
  }
}

std::string cannotReplaceMessage(const std::string& path, const std::vector<ProtectedFile>& inputs) {
  if (const std::string why = notReplaceableReason(path); !why.empty())
    return "cannot write " + path + ": " + why;
  for (const auto& in : inputs) {
    std::error_code ec;  // equivalent() compares device and inode numbers, links followed
    if (std::filesystem::equivalent(path, in.path, ec) && !ec)
      return "cannot write " + path + ": it is the same file as " + in.role + " " + in.path +
             ", which it would replace; choose another output file";
  }
  return {};
}

bool writeFileAtomic(const std::string& path, std::string_view content, std::string* error) {
  if (std::string why = cannotReplaceMessage(path); !why.empty()) {
    if (error) *error = std::move(why);
    return false;
  }
  // Unbuffered: each write reaches the file system at once and reports its own failure. Buffered,
  // a small text's only write happened in commit(), whose failure QSaveFile ignores: the target was
  // replaced by an empty file on a full disk.
  QSaveFile f(QString::fromStdString(path));
  auto fail = [&](const std::string& why) {
    if (error)
      *error =
          "cannot write " + path + ": " + (why.empty() ? "the write failed" : why) + " (nothing was changed)";
    f.cancelWriting();
    return false;
  };
  const auto qtReason = [&f] { return f.errorString().toStdString(); };
  if (!f.open(QIODevice::WriteOnly | QIODevice::Unbuffered)) return fail(qtReason());
  // A write may take part of the text (the disk fills up in the middle): the rest is written again,
  // and the write that takes nothing says why.
  const char* data = content.data();
  qint64 left = static_cast<qint64>(content.size());
  while (left > 0) {
    const qint64 n = f.write(data, left);
    if (n <= 0) return fail(qtReason());
    data += n;
    left -= n;
  }
  if (!f.flush()) return fail(qtReason());
#ifdef Q_OS_UNIX
  // On the disk before the rename, so that a crash leaves the old file or the new one; a file system
  // that could not keep the data (a full disk with delayed allocation, a network share) says so here.
  if (::fsync(f.handle()) != 0) return fail(std::strerror(errno));
#endif
  if (!f.commit()) return fail(qtReason());
  return true;
}

}  // namespace wirecal::session

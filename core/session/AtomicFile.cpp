#include "session/AtomicFile.h"

#include <QSaveFile>
#include <filesystem>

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

std::string cannotReplaceMessage(const std::string& path) {
  const std::string why = notReplaceableReason(path);
  return why.empty() ? why : "cannot write " + path + ": " + why;
}

bool writeFileAtomic(const std::string& path, const std::string& content, std::string* error) {
  QSaveFile f(QString::fromStdString(path));
  auto fail = [&](const QString& why) {
    if (error) *error = "cannot write " + path + ": " + why.toStdString();
    f.cancelWriting();
    return false;
  };
  if (std::string why = cannotReplaceMessage(path); !why.empty()) {
    if (error) *error = std::move(why);
    return false;
  }
  if (!f.open(QIODevice::WriteOnly)) return fail(f.errorString());
  const QByteArray bytes = QByteArray::fromStdString(content);
  if (f.write(bytes) != bytes.size()) return fail(f.errorString());
  if (!f.commit()) return fail(f.errorString());
  return true;
}

}  // namespace wirecal::session

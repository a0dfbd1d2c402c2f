#include "session/AtomicFile.h"

#include <QSaveFile>

namespace wirecal::session {

bool writeFileAtomic(const std::string& path, const std::string& content, std::string* error) {
  QSaveFile f(QString::fromStdString(path));
  auto fail = [&](const QString& why) {
    if (error) *error = "cannot write " + path + ": " + why.toStdString();
    f.cancelWriting();
    return false;
  };
  if (!f.open(QIODevice::WriteOnly)) return fail(f.errorString());
  const QByteArray bytes = QByteArray::fromStdString(content);
  if (f.write(bytes) != bytes.size()) return fail(f.errorString());
  if (!f.commit()) return fail(f.errorString());
  return true;
}

}  // namespace wirecal::session

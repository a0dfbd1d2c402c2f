#include "session/FileStorage.h"

#include "session/SessionFile.h"

namespace wirecal::session {

std::string FileStorage::pathOf(const Session& s) const {
  return folder_ + "/" + s.id + ".wirecal.json";
}

bool FileStorage::saveSession(const Session& s, std::string* error) {
  return writeSessionFile(pathOf(s), s, error);
}

std::optional<Session> FileStorage::startRevision(const Session& s, std::string* error) {
  Session rev = s;
  rev.id = newSessionId();
  rev.name = revisionName(s.name);
  rev.created = nowIso8601();
  rev.status = "teaching";
  if (!saveSession(rev, error)) return std::nullopt;
  return rev;
}

}  // namespace wirecal::session

#pragma once
// Session files in one folder as the storage of a session::SessionEditor, for when the session database
// cannot be used: every change writes the session's file <folder>/<id>.wirecal.json whole, atomically.

#include <string>

#include "session/SessionEditor.h"

namespace wirecal::session {

class FileStorage : public SessionStorage {
 public:
  explicit FileStorage(std::string folder) : folder_(std::move(folder)) {}
  std::string pathOf(const Session& s) const;

  bool saveSession(const Session& s, std::string* error) override;
  bool saveSetup(const Session& s, std::string* error) override { return saveSession(s, error); }
  bool saveSample(const Session& s, const Sample&, std::string* error) override {
    return saveSession(s, error);
  }
  bool deleteSample(const Session& s, const Sample&, std::string* error) override {
    return saveSession(s, error);
  }
  bool restoreSample(const Session& s, const Sample&, std::string* error) override {
    return saveSession(s, error);
  }
  bool isExported(const Session& s) const override { return s.status == "exported"; }
  std::optional<Session> startRevision(const Session& s, std::string* error) override;

 private:
  std::string folder_;
};

}  // namespace wirecal::session

#pragma once
// The session database as the storage of a session::SessionEditor: each edit is one transaction.

#include "session/SessionEditor.h"
#include "store/Store.h"

namespace wirecal::store {

class StoreStorage : public session::SessionStorage {
 public:
  explicit StoreStorage(Store& store) : store_(store) {}
  bool saveSession(const session::Session& s, std::string* error) override {
    return store_.saveSession(s, error);
  }
  bool saveSetup(const session::Session& s, std::string* error) override {
    return store_.saveSetup(s, error);
  }
  bool saveSample(const session::Session& s, const session::Sample& x, std::string* error) override {
    return store_.saveSample(s.id, x, error);
  }
  bool deleteSample(const session::Session& s, const session::Sample& x, std::string* error) override {
    return store_.deleteSample(s.id, x.robot, x.point, x.sample, error);
  }
  bool restoreSample(const session::Session& s, const session::Sample& x, std::string* error) override {
    return store_.restoreSample(s.id, x.robot, x.point, x.sample, error);
  }
  bool isExported(const session::Session& s) const override { return store_.hasExports(s.id); }
  std::optional<session::Session> startRevision(const session::Session& s, std::string* error) override {
    return store_.startRevision(s.id, error);
  }

 private:
  Store& store_;
};

}  // namespace wirecal::store

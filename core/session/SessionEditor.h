#pragma once
// The operator's edits of one session, with the rules that keep what is stored exactly what the operator
// saw: capture, numbering, enable / disable with a reason, delete and undo, the revision of an exported
// session, and where the operator stopped. Every change is persisted by one call to a SessionStorage
// (a sample is inserted, updated or deleted by its key) and is applied in memory only once that call
// succeeded. No Qt: the wizard's controller and headless tests drive it alike.

#include <optional>
#include <string>
#include <vector>

#include "session/Session.h"

namespace wirecal::session {

struct SampleKey {
  std::string robot;
  int point = 0;
  int sample = 0;
  bool operator==(const SampleKey&) const = default;
};

SampleKey keyOf(const Sample& s);

// Where an editor's changes go: one call per change.
class SessionStorage {
 public:
  virtual ~SessionStorage() = default;
  // The whole session: setup, samples and deleted samples (a new session, renamed robots).
  virtual bool saveSession(const Session& s, std::string* error) = 0;
  // Everything but the samples: name, cell, operator, reference, sensor, robots, points, status.
  virtual bool saveSetup(const Session& s, std::string* error) = 0;
  // One sample, inserted or updated by its key.
  virtual bool saveSample(const Session& s, const Sample& sample, std::string* error) = 0;
  // One sample moved to the session's deleted samples (it keeps its number there) and back.
  virtual bool deleteSample(const Session& s, const Sample& sample, std::string* error) = 0;
  virtual bool restoreSample(const Session& s, const Sample& sample, std::string* error) = 0;
  // An exported session is not edited in place: an edit starts a revision, a copy under a new id and
  // name (revisionName) linked to it, which the storage has saved when it returns it.
  virtual bool isExported(const Session& s) const = 0;
  virtual std::optional<Session> startRevision(const Session& s, std::string* error) = 0;
};

// The name of a revision of a session named `name`: "Cell A" -> "Cell A (revision 2)",
// "Cell A (revision 2)" -> "Cell A (revision 3)".
std::string revisionName(const std::string& name);

// What an edit did.
enum class EditStatus {
  Done,
  ReadOnly,       // the session is open read-only
  UnknownRobot,   // the robot is not in the session
  UnknownPoint,   // no calibration point with that number
  NoSuchSample,   // no sample with that key
  NothingToUndo,  // no delete to undo
  StorageFailed,  // the storage refused the change: nothing was changed (error says why)
};

struct EditOutcome {
  EditStatus status = EditStatus::Done;
  std::string error;        // the storage's reason (StorageFailed)
  SampleKey key;            // the sample the edit concerned
  std::string revision_of;  // not empty: this edit started a revision of that session (id)
  bool ok() const { return status == EditStatus::Done; }
};

// Why a TCP should not be captured without a second look.
enum class TcpConcern {
  None,
  Origin,     // 0, 0, 0: the robot's base origin, where no TCP can be
  Duplicate,  // the same as an earlier sample of this robot and point (to 0.001 mm)
};

struct TcpCheck {
  TcpConcern concern = TcpConcern::None;
  int same_as_sample = 0;  // Duplicate: that sample's number
};

class SessionEditor {
 public:
  // storage may be null: nothing is persisted (a session only looked at, or a test).
  explicit SessionEditor(SessionStorage* storage = nullptr) : storage_(storage) {}

  // Starts editing s. stored: it is already in the storage (opened); a new session is stored with its
  // first change.
  void reset(Session s, bool stored);
  const Session& session() const { return session_; }
  bool readOnly() const { return read_only_; }
  void setReadOnly(bool ro) { read_only_ = ro; }
  bool stored() const { return stored_; }

  // ---- setup ----
  EditOutcome setInfo(const std::string& name, const std::string& cell, const std::string& operator_name);
  // Samples of a renamed robot follow it (robots are matched by position in the list).
  EditOutcome setRobots(const std::vector<Robot>& robots, const std::string& reference);
  EditOutcome setNominal(int point, const std::optional<Vec3>& nominal_G_mm);
  EditOutcome setSensor(const std::string& sensor_json);
  EditOutcome setStatus(const std::string& status);

  // ---- samples ----
  // The next number of (robot, point): one more than any it has had, deleted ones included.
  int nextSampleNumber(const std::string& robot, int point) const;
  TcpCheck checkTcp(const std::string& robot, int point, const Vec3& tcp_mm) const;
  // Numbers s (robot, point and values as given) and stores it; the outcome's key names it.
  EditOutcome capture(Sample s);
  EditOutcome setEnabled(const SampleKey& key, bool enabled, const std::string& reason);
  EditOutcome remove(const SampleKey& key);
  // Restores the latest delete of this editor exactly as it was, into its own robot and point.
  EditOutcome undoRemove();
  bool canUndo() const { return !undo_.empty(); }
  const Sample* find(const SampleKey& key) const;
  std::vector<const Sample*> samples(const std::string& robot, int point) const;

  // Where the operator stopped: the robot and point of the latest capture (by timestamp, then order),
  // or nothing for a session without samples.
  std::optional<SampleKey> resumeAt() const;

 private:
  EditOutcome check(const std::string& robot, int point) const;
  // Before a change of sample `key`: open for writing, the sample there, a revision if exported.
  EditOutcome beginSampleEdit(const SampleKey& key);
  // Before a change to an exported session: switches to a new revision (filled into out).
  bool reviseIfExported(EditOutcome& out);
  // Persists a change made to `next` (a copy of the session) and adopts it once stored.
  template <class Store>
  EditOutcome commit(Session next, EditOutcome out, Store store);

  SessionStorage* storage_;
  Session session_;
  bool stored_ = false;
  bool read_only_ = false;
  std::vector<SampleKey> undo_;  // deletes of this editor, latest last
};

}  // namespace wirecal::session

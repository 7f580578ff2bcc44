// Every check a stored drumseg run can be given, in one pass (what
// `drumseg verify` prints): the root and /parameters (its digest), every
// frame (Fletcher-32, deflate, the frame digest, the frame checks), every
// frame's spins against their digest, every wall-contact sample against its
// digest, and the in-situ groups against theirs. Files of earlier formats
// get the checks their format has; what they lack is named. Damage is
// collected, one line per finding (up to `max_findings`), not thrown.
#pragma once

#include <string>
#include <vector>

namespace drumseg::io {

struct RunCheck {
  int format = 0;
  bool complete = false;
  long frames = 0;           // frames read whole
  long frames_stored = 0;
  long spin_rows = 0;        // frames whose spins matched their digest
  long wall_rows = 0;        // wall-contact rows read (with their samples' digests from format 5)
  int in_situ_groups = 0;    // in-situ groups read (with their digests from format 5)
  std::vector<std::string> unchecked;  // what this file's format has no digest for
  std::vector<std::string> notes;      // not damage: e.g. a last frame cut short by a kill
  std::vector<std::string> damage;     // one line per finding; empty: intact
  bool more = false;                   // findings past max_findings were left out
  bool intact() const { return damage.empty(); }
};

RunCheck check_run(const std::string& path, size_t max_findings = 20);

}  // namespace drumseg::io

// A run killed while HDF5 flushed can leave a file shorter than the end of
// file its superblock records: the superblock was written, the file not yet
// extended to its allocated end (HDF5 extends it last, with zeros, at the
// flush's end). H5Fopen refuses such a file as "truncated". The bytes past
// the physical end were never written, so extending the file with zeros to
// the recorded end is what the flush would have done.
#pragma once

#include <string>

namespace drumseg::sim {

// Extends the file with zeros to the end of file of its superblock (at
// offset 0, 8-byte addresses; versions 0-3) when it is shorter; true if it
// did. Anything else (not HDF5, another layout, long enough, or open in
// another process through HDF5, whose file lock it then holds) is left as
// is. A writer run with HDF5_USE_FILE_LOCKING=FALSE holds no lock.
bool extend_to_stored_end_of_file(const std::string& path);

}  // namespace drumseg::sim

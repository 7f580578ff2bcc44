// Line-by-line reading of a text file, plain or gzip (inflated by ISA-L's
// igzip), with the decompression in its own thread: a
// producer inflates the file into chunks of `chunk_bytes` and queues up to
// `queue_depth` of them; next() splits them into lines, joining a line that
// straddles two (or more) chunks. Lines are string_views valid until the next
// call. Errors throw std::runtime_error naming the file and the last line read.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

namespace drumseg::io {

class ByteSource;

class LineReader {
 public:
  // A line longer than max_line_bytes is an error naming the file and the
  // line: a dump's lines hold one atom or a header (< 1 kB); a gzip bomb of
  // one 3 GB line would otherwise take gigabytes before failing.
  static constexpr size_t kMaxLineBytes = size_t{64} << 20;
  explicit LineReader(const std::string& path, size_t chunk_bytes = size_t{1} << 20, size_t queue_depth = 8,
                      size_t max_line_bytes = kMaxLineBytes);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // False at the end of the file. `terminated` is false for a last line
  // without its newline. A trailing '\r' of a terminated line is dropped.
  bool next(std::string_view& line, bool& terminated);
  long line_number() const { return line_number_; }
  // True when the gzip stream ended early (truncated file); known once the
  // reader has reached the end.
  bool stream_cut() const { return stream_cut_; }

 private:
  struct Chunk {
    std::vector<char> data;
    std::string error;  // corrupt data: the inflater's message; the chunk holds nothing
    bool cut = false;   // the gzip stream ended early after this chunk's data
    bool last = false;  // nothing follows
  };
  void produce();       // the producer thread's loop
  bool take_chunk();    // the next chunk into current_; false when there is none
  [[noreturn]] void throw_too_long() const;  // the line being read passed max_line_bytes_

  std::string path_;
  std::unique_ptr<ByteSource> source_;
  size_t chunk_bytes_, queue_depth_, max_line_bytes_;

  std::mutex mutex_;
  std::condition_variable filled_, drained_;
  std::deque<Chunk> queue_;
  std::vector<std::vector<char>> spare_;  // buffers handed back for reuse
  bool stop_ = false;
  std::thread producer_;

  Chunk current_;
  size_t pos_ = 0;
  bool done_ = false;        // the last chunk has been taken
  std::string carry_;        // a line that straddles chunks
  bool carry_returned_ = false;
  bool stream_cut_ = false;
  long line_number_ = 0;
};

}  // namespace drumseg::io

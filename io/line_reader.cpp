#include "line_reader.h"

#include <isa-l/igzip_lib.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace drumseg::io {

// The bytes of a file, inflated when it is gzip (one member or several, as
// zlib's gzread reads them) and as they are otherwise. The inflater is
// ISA-L's igzip: 2-3x zlib's speed, which bounds how fast a dump is read.
class ByteSource {
 public:
  explicit ByteSource(const std::string& path) : file_(std::fopen(path.c_str(), "rb")) {
    if (!file_) throw std::runtime_error(path + ": cannot open");
    in_.resize(size_t{1} << 18);
    fill();
    gzip_ = avail_ >= 2 && in_[0] == 0x1f && in_[1] == 0x8b;
    if (gzip_) start_member();
  }
  ~ByteSource() { std::fclose(file_); }
  ByteSource(const ByteSource&) = delete;
  ByteSource& operator=(const ByteSource&) = delete;

  // Up to n bytes into out; fewer only at the end, at a cut stream (cut())
  // or at corrupt data (error(), the bytes before it kept).
  size_t read(char* out, size_t n) {
    return gzip_ ? inflate(reinterpret_cast<uint8_t*>(out), n) : copy(out, n);
  }
  bool cut() const { return cut_; }
  const std::string& error() const { return error_; }

 private:
  // More of the file, after the avail_ bytes not used yet (moved to the front).
  void fill() {
    if (avail_ > 0) std::memmove(in_.data(), next_, avail_);
    const size_t more = std::fread(in_.data() + avail_, 1, in_.size() - avail_, file_);
    next_ = in_.data();
    avail_ += more;
    eof_ = more == 0;
  }
  // fill() for the inflater, whose input position is its own.
  void refill() {
    next_ = state_->next_in;
    avail_ = state_->avail_in;
    fill();
    state_->next_in = next_;
    state_->avail_in = static_cast<uint32_t>(avail_);
  }
  void start_member() {
    isal_inflate_init(state_.get());
    state_->crc_flag = ISAL_GZIP;
    state_->next_in = next_;
    state_->avail_in = static_cast<uint32_t>(avail_);
  }
  size_t copy(char* out, size_t n) {
    size_t got = 0;
    while (got < n && !eof_) {
      if (avail_ == 0) {
        fill();
        continue;
      }
      const size_t k = std::min(n - got, avail_);
      std::memcpy(out + got, next_, k);
      got += k;
      next_ += k;
      avail_ -= k;
    }
    return got;
  }
  size_t inflate(uint8_t* out, size_t n) {
    inflate_state& st = *state_;
    size_t got = 0;
    while (got < n && !done_) {
      if (st.avail_in == 0 && !eof_) refill();
      if (st.block_state == ISAL_BLOCK_FINISH) {
        // Another member follows, or nothing (zlib ignores what follows but a member).
        if (st.avail_in < 2 && !eof_) {  // a member's first byte alone: read on
          refill();
          continue;
        }
        if (st.avail_in < 2 || st.next_in[0] != 0x1f || st.next_in[1] != 0x8b) {
          done_ = true;
          break;
        }
        next_ = st.next_in;
        avail_ = st.avail_in;
        start_member();
      }
      st.next_out = out + got;
      st.avail_out = static_cast<uint32_t>(std::min<size_t>(n - got, UINT32_MAX));
      const uint32_t in_before = st.avail_in, out_before = st.avail_out;
      const int r = isal_inflate(&st);
      got += out_before - st.avail_out;
      if (r < 0) {
        error_ = message(r);
        done_ = true;
      } else if (st.block_state != ISAL_BLOCK_FINISH && st.avail_in == in_before && st.avail_out == out_before) {
        if (st.avail_in > 0) {
          error_ = message(r);
          done_ = true;
        } else if (eof_) {  // the file ends inside a member: a killed writer
          cut_ = done_ = true;
        }
      }
    }
    return got;
  }
  static std::string message(int r) {
    switch (r) {
      case ISAL_INVALID_BLOCK: return "invalid deflate block";
      case ISAL_INVALID_SYMBOL: return "invalid deflate symbol";
      case ISAL_INVALID_LOOKBACK: return "invalid distance too far back";
      case ISAL_INVALID_WRAPPER: return "invalid gzip header";
      case ISAL_UNSUPPORTED_METHOD: return "unsupported compression method";
      case ISAL_INCORRECT_CHECKSUM: return "incorrect data check";
      default: return "inflate error " + std::to_string(r);
    }
  }

  std::FILE* file_;
  std::vector<uint8_t> in_;
  uint8_t* next_ = nullptr;
  size_t avail_ = 0;
  bool eof_ = false, gzip_ = false, done_ = false, cut_ = false;
  std::string error_;
  std::unique_ptr<inflate_state> state_ = std::make_unique<inflate_state>();
};

LineReader::LineReader(const std::string& path, size_t chunk_bytes, size_t queue_depth, size_t max_line_bytes)
    : path_(path),
      chunk_bytes_(chunk_bytes > 0 ? chunk_bytes : 1),
      queue_depth_(queue_depth > 0 ? queue_depth : 1),
      max_line_bytes_(max_line_bytes) {
  source_ = std::make_unique<ByteSource>(path);
  producer_ = std::thread([this] { produce(); });
}

LineReader::~LineReader() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  drained_.notify_all();
  producer_.join();
}

void LineReader::produce() {
  for (;;) {
    Chunk c;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      drained_.wait(lock, [&] { return stop_ || queue_.size() < queue_depth_; });
      if (stop_) return;
      if (!spare_.empty()) {
        c.data = std::move(spare_.back());
        spare_.pop_back();
      }
    }
    c.data.resize(chunk_bytes_);
    const size_t got = source_->read(c.data.data(), chunk_bytes_);
    if (!source_->error().empty()) {
      c.error = source_->error();
      c.data.clear();
      c.last = true;
    } else {
      c.data.resize(got);
      // A gzip stream cut short (a killed run): keep what was decompressed
      // and end there, so that only the last, incomplete frame is lost.
      c.cut = source_->cut();
      c.last = c.cut || got < chunk_bytes_;
    }
    const bool last = c.last;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      queue_.push_back(std::move(c));
    }
    filled_.notify_one();
    if (last) return;
  }
}

bool LineReader::take_chunk() {
  if (done_) return false;
  Chunk c;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    filled_.wait(lock, [&] { return !queue_.empty(); });
    c = std::move(queue_.front());
    queue_.pop_front();
    if (current_.data.capacity() > 0) spare_.push_back(std::move(current_.data));
  }
  drained_.notify_one();
  if (!c.error.empty())
    throw std::runtime_error(path_ + ": corrupt gzip data after line " + std::to_string(line_number_) + " (" +
                             c.error + ")");
  if (c.cut) stream_cut_ = true;
  done_ = c.last;
  current_ = std::move(c);
  pos_ = 0;
  return true;
}

void LineReader::throw_too_long() const {
  throw std::runtime_error(path_ + ": line " + std::to_string(line_number_ + 1) + " is longer than " +
                           std::to_string(max_line_bytes_ >> 20) + " MiB (" + std::to_string(max_line_bytes_) +
                           " bytes): not a text dump, or a damaged one");
}

bool LineReader::next(std::string_view& line, bool& terminated) {
  if (carry_returned_) {
    carry_.clear();
    carry_returned_ = false;
  }
  for (;;) {
    const char* start = current_.data.data() + pos_;
    const size_t left = current_.data.size() - pos_;
    const char* nl = left > 0 ? static_cast<const char*>(std::memchr(start, '\n', left)) : nullptr;
    if (nl) {
      const size_t len = static_cast<size_t>(nl - start);
      if (carry_.size() + len > max_line_bytes_) {
        pos_ = current_.data.size();
        carry_.clear();
        throw_too_long();
      }
      pos_ += len + 1;
      if (carry_.empty()) {
        line = std::string_view(start, len);
      } else {
        carry_.append(start, len);
        line = carry_;
        carry_returned_ = true;
      }
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      terminated = true;
      ++line_number_;
      return true;
    }
    if (carry_.size() + left > max_line_bytes_)
      throw_too_long();
    carry_.append(start, left);
    pos_ = current_.data.size();
    if (!take_chunk()) {
      if (carry_.empty()) return false;
      line = carry_;
      carry_returned_ = true;
      terminated = false;
      ++line_number_;
      return true;
    }
  }
}

}  // namespace drumseg::io

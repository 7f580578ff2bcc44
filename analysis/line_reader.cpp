#include "line_reader.h"

#include <zlib.h>

#include <cstring>
#include <stdexcept>

namespace drumseg::analysis {

LineReader::LineReader(const std::string& path, size_t chunk_bytes, size_t queue_depth)
    : path_(path), chunk_bytes_(chunk_bytes > 0 ? chunk_bytes : 1), queue_depth_(queue_depth > 0 ? queue_depth : 1) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error(path + ": cannot open");
  gzbuffer(f, 1 << 18);
  file_ = f;
  try {
    producer_ = std::thread([this] { produce(); });
  } catch (...) {
    gzclose(f);
    throw;
  }
}

LineReader::~LineReader() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  drained_.notify_all();
  producer_.join();
  gzclose(static_cast<gzFile>(file_));
}

void LineReader::produce() {
  gzFile f = static_cast<gzFile>(file_);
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
    const int got = gzread(f, c.data.data(), static_cast<unsigned>(chunk_bytes_));
    int err = Z_OK;
    const char* msg = gzerror(f, &err);
    if (got < 0 || (err != Z_OK && err != Z_BUF_ERROR)) {
      c.error = msg ? msg : "zlib error";
      c.data.clear();
      c.last = true;
    } else {
      c.data.resize(static_cast<size_t>(got));
      // A gzip stream cut short (a killed run): keep what was decompressed
      // and end there, so that only the last, incomplete frame is lost.
      c.cut = err == Z_BUF_ERROR;
      c.last = c.cut || static_cast<size_t>(got) < chunk_bytes_;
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

}  // namespace drumseg::analysis

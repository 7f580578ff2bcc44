// libFuzzer harness: LAMMPS dump text, read by DumpFrameSource and analysed
// end to end. Expected outcomes are a result or a std::exception (bad input,
// one message); a crash, a sanitizer report, a leak, a timeout or a label
// drawn from a non-finite index is a bug. With DRUMSEG_FUZZ_GZIP the input
// is gzip-compressed first, and the first byte may cut the compressed
// stream short (a killed run's file).
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <exception>
#include <vector>

#include "analysis/analyze.h"
#include "io/dump_reader.h"
#include "fuzz_input.h"

using namespace drumseg::analysis;
using namespace drumseg::io;

namespace {

#ifdef DRUMSEG_FUZZ_GZIP
// The first byte: with its high bit set, the compressed stream is cut at
// (byte & 0x7f) / 128 of its length. The rest is the dump text.
std::string gzip_scratch(const uint8_t* data, size_t size) {
  const uint8_t control = size > 0 ? data[0] : 0;
  if (size > 0) {
    ++data;
    --size;
  }
  const std::string path = drumseg::fuzz::scratch_path("dump.gz");
  gzFile gz = gzopen(path.c_str(), "wb");
  if (size > 0) gzwrite(gz, data, static_cast<unsigned>(size));
  gzclose(gz);
  if (control & 0x80) {
    const auto full = std::filesystem::file_size(path);
    std::filesystem::resize_file(path, full * (control & 0x7f) / 128);
  }
  return path;
}
#endif

void read_all(const std::string& path, const DumpOptions& options) {
  drumseg::fuzz::expect_result_or_error([&] {
    DumpFrameSource src(path, options, [](const std::string&) {});
    src.time_range();
    Frame fr;
    for (int k = 0; k < 1000 && src.next(fr); ++k) {
    }
  });
  drumseg::fuzz::expect_result_or_error([&] {
    auto frames = open_frames(path, options, [](const std::string&) {});
    AnalysisOptions o;
    o.steady_window = false;
    const AnalysisResult r = analyze(*frames, nullptr, RunMetadata{}, o);
    const SegregationIndices& ix = r.indices;
    if (!std::isfinite(ix.vertical) || !std::isfinite(ix.radial) || !std::isfinite(ix.eyes)) __builtin_trap();
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
#ifdef DRUMSEG_FUZZ_GZIP
  const std::string path = gzip_scratch(data, size);
#else
  const std::string path = drumseg::fuzz::write_scratch("dump", data, size);
#endif
  // Species from types and dt given (reaches the frames), then from the
  // file's own columns (mass, radius) with the time from ITEM: TIME.
  DumpOptions typed;
  typed.dt = 1e-5;
  typed.heavy_types = {2};
  read_all(path, typed);
  read_all(path, DumpOptions{});
  return 0;
}

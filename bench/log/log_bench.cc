// Record-log throughput. Appends go to the page cache (no fsync), which is
// what a crash-safe-against-SIGKILL log costs; reads come from a warm page
// cache. Files live in $GROUNDED_BENCH_DIR (default: the temp directory) and
// are removed afterwards.
//
//   build-<you>/bench/log/bench_log --benchmark_min_time=1
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include "engine/record_log.h"

namespace grounded {
namespace {

namespace fs = std::filesystem;

// Start a fresh file after this many bytes, so that long runs do not fill the disk.
constexpr uint64_t kFileLimit = 256u << 20;

std::string bench_path(const std::string& name) {
  const char* dir = std::getenv("GROUNDED_BENCH_DIR");
  return ((dir && *dir) ? fs::path(dir) : fs::temp_directory_path()) /
         ("grounded_bench_" + std::to_string(::getpid()) + "_" + name);
}

LogRecord sample_record(size_t payload_bytes) {
  LogRecord r;
  r.stream = 1;
  r.timestamp_ns = 123'456'789;
  r.meta = {"cup_3", 7, "drop_block", "b2", "audio"};
  r.type = "AudioBlock";
  std::mt19937_64 gen(1);
  r.payload.resize(payload_bytes);
  for (auto& c : r.payload) c = static_cast<char>(gen());
  return r;
}

nlohmann::json bench_header() { return {{"graph", "bench"}, {"streams", {{{"name", "s"}}}}}; }

void BM_LogAppend(benchmark::State& state) {
  const LogRecord record = sample_record(static_cast<size_t>(state.range(0)));
  const std::string path = bench_path("append.log");
  auto writer = LogWriter::create(path, bench_header());
  if (!writer) return state.SkipWithError(writer.error().to_string().c_str());
  for (auto _ : state) {
    if (!writer->append(record)) return state.SkipWithError("append failed");
    if (writer->bytes_written() > kFileLimit) {
      state.PauseTiming();
      writer = LogWriter::create(path, bench_header());
      state.ResumeTiming();
    }
  }
  (void)writer->close();
  fs::remove(path);
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_LogAppend)->Arg(64)->Arg(1 << 20);

// The floor: the same number of bytes per record with one bare write(2).
void BM_RawWrite(benchmark::State& state) {
  const LogRecord record = sample_record(static_cast<size_t>(state.range(0)));
  const std::string path = bench_path("raw.bin");
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  uint64_t written = 0;
  for (auto _ : state) {
    if (::write(fd, record.payload.data(), record.payload.size()) < 0)
      return state.SkipWithError("write failed");
    written += record.payload.size();
    if (written > kFileLimit) {
      state.PauseTiming();
      ::close(fd);
      fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      written = 0;
      state.ResumeTiming();
    }
  }
  ::close(fd);
  fs::remove(path);
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_RawWrite)->Arg(64)->Arg(1 << 20);

// A log of ~64 MiB of payload, read record by record, reopened at its end.
void BM_LogRead(benchmark::State& state) {
  const size_t bytes = static_cast<size_t>(state.range(0));
  const std::string path = bench_path("read.log");
  {
    auto writer = LogWriter::create(path, bench_header());
    if (!writer) return state.SkipWithError(writer.error().to_string().c_str());
    const LogRecord record = sample_record(bytes);
    for (size_t n = 0; n < std::max<size_t>(64, (64u << 20) / (bytes + 64)); ++n)
      if (!writer->append(record)) return state.SkipWithError("append failed");
    if (!writer->close()) return state.SkipWithError("close failed");
  }
  auto reader = LogReader::open(path);
  if (!reader) return state.SkipWithError(reader.error().to_string().c_str());
  for (auto _ : state) {
    auto r = reader->next();
    if (!r) return state.SkipWithError(r.error().to_string().c_str());
    if (!*r) {
      state.PauseTiming();
      reader = LogReader::open(path);
      r = reader->next();
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(r);
  }
  fs::remove(path);
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_LogRead)->Arg(64)->Arg(1 << 20);

// The floor: pread(2) of the same bytes into a reused buffer.
void BM_RawRead(benchmark::State& state) {
  const size_t bytes = static_cast<size_t>(state.range(0));
  const std::string path = bench_path("rawread.bin");
  const size_t count = std::max<size_t>(64, (64u << 20) / bytes);
  {
    const LogRecord record = sample_record(bytes);
    int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    for (size_t n = 0; n < count; ++n)
      if (::write(fd, record.payload.data(), bytes) < 0) return state.SkipWithError("write failed");
    ::close(fd);
  }
  const int fd = ::open(path.c_str(), O_RDONLY);
  std::string buffer(bytes, '\0');
  size_t n = 0;
  for (auto _ : state) {
    if (::pread(fd, buffer.data(), bytes, static_cast<off_t>(n * bytes)) < 0)
      return state.SkipWithError("read failed");
    n = (n + 1) % count;
    benchmark::DoNotOptimize(buffer.data());
  }
  ::close(fd);
  fs::remove(path);
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_RawRead)->Arg(64)->Arg(1 << 20);

void BM_Crc32(benchmark::State& state) {
  const LogRecord record = sample_record(static_cast<size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(log_crc32(record.payload));
  state.SetBytesProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Crc32)->Arg(64)->Arg(1 << 20);

}  // namespace
}  // namespace grounded

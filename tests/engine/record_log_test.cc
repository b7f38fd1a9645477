#include "engine/record_log.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "engine/bytes.h"
#include "engine/record_log_scan.h"

// Sanitizers reserve terabytes of address space: no RLIMIT_AS test there.
#if defined(__SANITIZE_ADDRESS__)
#define GROUNDED_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GROUNDED_TEST_ASAN 1
#endif
#endif

namespace grounded {
namespace {

namespace fs = std::filesystem;

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_file(const std::string& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Record i of a test log: every field depends on i, payload bytes from a
// seeded generator (NULs and high bytes included).
LogRecord make_record(uint64_t i, size_t payload_bytes) {
  LogRecord r;
  r.stream = static_cast<uint32_t>(i % 3);
  r.timestamp_ns = static_cast<int64_t>(i) * 1'000'000 - 5'000'000;
  if (i % 7 != 0) {
    r.meta.object = "cup_" + std::to_string(i % 4);
    r.meta.trial = static_cast<int64_t>(i % 5);
    r.meta.behaviour = i % 2 ? "drop_block" : "shake";
    r.meta.block = "b" + std::to_string(i % 6);
    r.meta.modality = i % 3 ? "audio" : "vision";
  }
  r.type = r.stream == 0 ? "Matrix" : r.stream == 1 ? "AudioBlock" : "Labels";
  std::mt19937_64 gen(i);
  r.payload.resize(payload_bytes);
  for (auto& c : r.payload) c = static_cast<char>(gen());
  return r;
}

nlohmann::json test_header() {
  return {{"graph_text", "graph: demo\nnodes:\n  - id: a\n"},
          {"params", {{"k", 3}, {"name", "d\u00e9mo"}}},
          {"seed", 42},
          {"versions", {{"grounded", "0.1.0"}}},
          {"streams",
           {{{"name", "features"}, {"type", "Matrix"}},
            {{"name", "audio"}, {"type", "AudioBlock"}},
            {{"name", "labels"}, {"type", "Labels"}}}}};
}

class RecordLog : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "grounded_log_XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (fs::path(dir_) / name).string(); }

  // Writes records to `name`; returns each frame's [start, end) offsets.
  std::vector<std::pair<uint64_t, uint64_t>> write_log(const std::string& name,
                                                       const std::vector<LogRecord>& records,
                                                       bool close = true) {
    std::vector<std::pair<uint64_t, uint64_t>> frames;
    auto writer = LogWriter::create(path(name), test_header());
    EXPECT_TRUE(writer) << writer.error().to_string();
    for (const auto& r : records) {
      const uint64_t start = writer->bytes_written();
      EXPECT_TRUE(writer->append(r));
      frames.emplace_back(start, writer->bytes_written());
    }
    if (close) {
      const uint64_t start = writer->bytes_written();
      EXPECT_TRUE(writer->close());
      frames.emplace_back(start, fs::file_size(path(name)));
    }
    return frames;
  }

  // Reads every record; fails the test on an error.
  static std::vector<LogRecord> read_all(LogReader& reader) {
    std::vector<LogRecord> out;
    for (;;) {
      auto r = reader.next();
      EXPECT_TRUE(r) << r.error().to_string();
      if (!r || !*r) return out;
      out.push_back(std::move(**r));
    }
  }

  std::string dir_;
};

TEST(LogCrc, IsCrc32IsoHdlc) {
  EXPECT_EQ(log_crc32("123456789"), 0xCBF43926u);
  EXPECT_EQ(log_crc32(""), 0u);
  EXPECT_EQ(log_crc32("56789", log_crc32("1234")), 0xCBF43926u);
}

TEST_F(RecordLog, ByteLayoutMatchesTheDocumentation) {
  auto writer = LogWriter::create(path("layout.log"), {{"a", 1}});
  ASSERT_TRUE(writer);
  LogRecord r;
  r.stream = 2;
  r.timestamp_ns = -3;
  r.meta.object = "cup";
  r.meta.trial = 4;
  r.type = "T";
  r.payload = "xy";
  ASSERT_TRUE(writer->append(r));
  ASSERT_TRUE(writer->close());

  ByteWriter expect;
  expect.write_raw("\x89GRLOG\r\n", 8);
  expect.write_u32(1);  // version
  expect.write_u32(0);  // flags
  const std::string header = R"({"a":1})";
  expect.write_raw("GHDR", 4);
  expect.write_u32(static_cast<uint32_t>(header.size()));
  expect.write_u32(~static_cast<uint32_t>(header.size()));
  expect.write_u32(log_crc32(header));
  expect.write_raw(header.data(), header.size());
  ByteWriter body;
  body.write_u32(2);
  body.write_i64(-3);
  body.write_string("cup");
  body.write_i64(4);
  body.write_string("");
  body.write_string("");
  body.write_string("");
  body.write_string("T");
  body.write_blob("xy");
  expect.write_raw("GREC", 4);
  expect.write_u32(static_cast<uint32_t>(body.size()));
  expect.write_u32(~static_cast<uint32_t>(body.size()));
  expect.write_u32(log_crc32(body.data()));
  expect.write_raw(body.data().data(), body.size());
  ByteWriter end;
  end.write_u64(1);  // records
  end.write_u64(2);  // payload bytes
  expect.write_raw("GEND", 4);
  expect.write_u32(16);
  expect.write_u32(~16u);
  expect.write_u32(log_crc32(end.data()));
  expect.write_raw(end.data().data(), end.size());
  EXPECT_EQ(read_file(path("layout.log")), expect.data());
}

TEST_F(RecordLog, ManyRecordsRoundTrip) {
  std::vector<LogRecord> records;
  for (uint64_t i = 0; i < 2000; ++i) records.push_back(make_record(i, (i * 37) % 700));
  // Large bodies take the reader's direct path; one just under the window,
  // one just over, one of 1 MiB + 3.
  records.push_back(make_record(2000, 256 * 1024 - 100));
  records.push_back(make_record(2001, 256 * 1024 + 1));
  records.push_back(make_record(2002, (1 << 20) + 3));
  records.push_back(make_record(2003, 0));
  records[5].timestamp_ns = std::numeric_limits<int64_t>::min();
  records[6].timestamp_ns = std::numeric_limits<int64_t>::max();
  records[7].stream = std::numeric_limits<uint32_t>::max();
  records[8].type = std::string("odd\0type", 8);
  write_log("many.log", records);

  auto reader = LogReader::open(path("many.log"));
  ASSERT_TRUE(reader) << reader.error().to_string();
  const auto back = read_all(*reader);
  ASSERT_EQ(back.size(), records.size());
  for (size_t i = 0; i < records.size(); ++i) ASSERT_EQ(back[i], records[i]) << "record " << i;
  EXPECT_TRUE(reader->complete());
  EXPECT_FALSE(reader->truncated());
  EXPECT_EQ(reader->records_read(), records.size());
  auto again = reader->next();  // stays at the end
  ASSERT_TRUE(again);
  EXPECT_FALSE(*again);
}

TEST_F(RecordLog, HeaderRoundTrips) {
  write_log("h.log", {});
  auto reader = LogReader::open(path("h.log"));
  ASSERT_TRUE(reader) << reader.error().to_string();
  EXPECT_EQ(reader->header(), test_header());
  EXPECT_EQ(reader->header()["params"]["name"], "d\u00e9mo");
  EXPECT_EQ(reader->format_version(), kLogFormatVersion);
  auto first = reader->next();
  ASSERT_TRUE(first);
  EXPECT_FALSE(*first);
  EXPECT_TRUE(reader->complete());
}

TEST_F(RecordLog, BadHeadersAreErrorsNotExceptions) {
  auto not_object = LogWriter::create(path("a.log"), nlohmann::json::array({1, 2}));
  ASSERT_FALSE(not_object);
  EXPECT_NE(not_object.error().message().find("JSON object"), std::string::npos);
  auto bad_utf8 = LogWriter::create(path("b.log"), {{"name", "\xff\xfe"}});
  ASSERT_FALSE(bad_utf8);
  EXPECT_NE(bad_utf8.error().message().find("cannot be written as JSON"), std::string::npos);
}

TEST_F(RecordLog, WriterErrorsNameThePath) {
  const std::string missing = path("no/such/dir/x.log");
  auto writer = LogWriter::create(missing, test_header());
  ASSERT_FALSE(writer);
  EXPECT_EQ(writer.error().where().file, missing);
  EXPECT_NE(writer.error().to_string().find("cannot create log"), std::string::npos);

  auto ok = LogWriter::create(path("c.log"), test_header());
  ASSERT_TRUE(ok);
  ASSERT_TRUE(ok->close());
  EXPECT_TRUE(ok->close());  // a second close is fine
  auto late = ok->append(make_record(0, 4));
  ASSERT_FALSE(late);
  EXPECT_NE(late.error().message().find("closed"), std::string::npos);
}

TEST_F(RecordLog, DestructorAndMoveCloseTheLog) {
  {
    auto writer = LogWriter::create(path("d.log"), test_header());
    ASSERT_TRUE(writer);
    LogWriter moved = std::move(*writer);
    ASSERT_TRUE(moved.append(make_record(1, 10)));
  }
  auto reader = LogReader::open(path("d.log"));
  ASSERT_TRUE(reader);
  EXPECT_EQ(read_all(*reader).size(), 1u);
  EXPECT_TRUE(reader->complete());
}

TEST_F(RecordLog, OpenRejectsFilesThatAreNotLogs) {
  write_file(path("empty"), "");
  write_file(path("text"), "graph: demo\nnodes: []\n");
  auto check = [&](const std::string& file, const std::string& expected) {
    auto reader = LogReader::open(path(file));
    ASSERT_FALSE(reader) << file;
    EXPECT_NE(reader.error().message().find(expected), std::string::npos)
        << file << ": " << reader.error().message();
    EXPECT_EQ(reader.error().where().file, path(file));
  };
  check("empty", "empty file");
  check("text", "not a grounded log");
  EXPECT_FALSE(LogReader::open(path("missing")));

  write_log("good.log", {make_record(0, 8)});
  const std::string good = read_file(path("good.log"));
  std::string v2 = good;
  v2[8] = 2;
  write_file(path("v2"), v2);
  check("v2", "log format version 2 is not supported");
  std::string flags = good;
  flags[12] = 1;
  write_file(path("flags"), flags);
  check("flags", "unknown flags 0x00000001");
}

TEST_F(RecordLog, TruncationAtEveryByteKeepsEveryWholeRecord) {
  std::vector<LogRecord> records;
  for (uint64_t i = 0; i < 5; ++i) records.push_back(make_record(i, i * 9));
  const auto frames = write_log("full.log", records);
  const std::string full = read_file(path("full.log"));
  const uint64_t header_end = frames.front().first;

  // From the whole file down, cutting one byte more each time (in place:
  // rewriting a truncated file costs ext4 a flush each time).
  write_file(path("cut.log"), full);
  for (uint64_t cut = full.size() + 1; cut-- > 0;) {
    SCOPED_TRACE("cut at " + std::to_string(cut));
    ASSERT_EQ(::truncate(path("cut.log").c_str(), static_cast<off_t>(cut)), 0);
    auto reader = LogReader::open(path("cut.log"));
    if (cut < header_end) {
      // No header, no log: an error, never a crash.
      ASSERT_FALSE(reader);
      continue;
    }
    ASSERT_TRUE(reader) << reader.error().to_string();
    const auto back = read_all(*reader);
    size_t whole = 0;  // data frames that end at or before the cut
    uint64_t last_end = header_end;
    for (size_t f = 0; f < records.size(); ++f)
      if (frames[f].second <= cut) {
        ++whole;
        last_end = frames[f].second;
      }
    ASSERT_EQ(back.size(), whole);
    for (size_t i = 0; i < whole; ++i) EXPECT_EQ(back[i], records[i]);
    const bool at_boundary = cut == last_end || cut == full.size();
    EXPECT_EQ(reader->truncated(), !at_boundary);
    if (!at_boundary) {
      EXPECT_EQ(reader->truncated_at_offset(), last_end);
    }
    EXPECT_EQ(reader->complete(), cut == full.size());
  }
}

TEST_F(RecordLog, EverySingleBitFlipIsDetectedAtItsFrame) {
  std::vector<LogRecord> records;
  for (uint64_t i = 0; i < 3; ++i) records.push_back(make_record(i, 5 + i));
  const auto frames = write_log("flip.log", records);
  const std::string full = read_file(path("flip.log"));
  const uint64_t header_end = frames.front().first;
  // Flips each bit in place and back (see the truncation test).
  const std::string damaged = path("flip.log");
  const int fd = ::open(damaged.c_str(), O_WRONLY);
  ASSERT_GE(fd, 0);
  auto put = [&](uint64_t at, char byte) {
    ASSERT_EQ(::pwrite(fd, &byte, 1, static_cast<off_t>(at)), 1);
  };
  for (uint64_t byte = 0; byte < full.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      SCOPED_TRACE("bit " + std::to_string(bit) + " of byte " + std::to_string(byte));
      put(byte, static_cast<char>(full[byte] ^ (1 << bit)));
      auto reader = LogReader::open(damaged);
      put(byte, full[byte]);
      if (byte < header_end) {
        ASSERT_FALSE(reader);  // preamble or header frame
        continue;
      }
      ASSERT_TRUE(reader) << reader.error().to_string();
      size_t frame = 0;
      while (frames[frame].second <= byte) ++frame;
      for (size_t i = 0; i < frame; ++i) {
        auto r = reader->next();
        ASSERT_TRUE(r && *r);
        EXPECT_EQ(**r, records[i]);
      }
      auto bad = reader->next();
      ASSERT_FALSE(bad);
      const std::string where = "corrupt log at byte offset " + std::to_string(frames[frame].first);
      ASSERT_NE(bad.error().message().find(where), std::string::npos) << bad.error().message();
      EXPECT_EQ(reader->error_offset(), frames[frame].first);
      EXPECT_FALSE(reader->next());  // the error sticks
    }
  }
  ::close(fd);
}

TEST_F(RecordLog, BodyFlipNamesACrcMismatch) {
  std::vector<LogRecord> records = {make_record(0, 10), make_record(1, (1 << 20) + 5),
                                    make_record(2, 10)};
  const auto frames = write_log("crc.log", records);
  for (size_t f : {size_t{0}, size_t{1}}) {
    std::string bytes = read_file(path("crc.log"));
    const uint64_t payload_byte = frames[f].second - 2;  // inside the payload
    bytes[payload_byte] = static_cast<char>(bytes[payload_byte] ^ 0x10);
    write_file(path("bad.log"), bytes);
    auto reader = LogReader::open(path("bad.log"));
    ASSERT_TRUE(reader);
    for (size_t i = 0; i < f; ++i) ASSERT_TRUE(reader->next());
    auto bad = reader->next();
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().message().find("byte offset " + std::to_string(frames[f].first) +
                                         ": CRC mismatch"),
              std::string::npos)
        << bad.error().message();
  }
}

// Overwrites the length and check fields of the frame at `at`.
void set_length(std::string& bytes, uint64_t at, uint32_t length, uint32_t check) {
  ByteWriter w;
  w.write_u32(length);
  w.write_u32(check);
  bytes.replace(at + 4, 8, w.data());
}

TEST_F(RecordLog, GarbageLengthIsAnErrorNotAnAllocation) {
  std::vector<LogRecord> records = {make_record(0, 10), make_record(1, 10), make_record(2, 10)};
  const auto frames = write_log("len.log", records);
  const std::string good = read_file(path("len.log"));
  const uint64_t at = frames[1].first;

  struct Case {
    uint32_t length, check;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {0xFFFFFFF0u, ~0xFFFFFFF0u, "exceeds the limit"},
      {kLogMaxBodyBytes + 1, ~(kLogMaxBodyBytes + 1), "exceeds the limit"},
      {0xFFFFFFF0u, 0x12345678u, "does not match its check field"},
      {20, ~21u, "does not match its check field"},
  };
  for (const auto& c : cases) {
    std::string bytes = good;
    set_length(bytes, at, c.length, c.check);
    write_file(path("bad.log"), bytes);
    auto reader = LogReader::open(path("bad.log"));
    ASSERT_TRUE(reader);
    ASSERT_TRUE(reader->next());
    auto bad = reader->next();
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().message().find("byte offset " + std::to_string(at) + ": "),
              std::string::npos);
    EXPECT_NE(bad.error().message().find(c.expected), std::string::npos) << bad.error().message();
  }

  // A consistent length within the limit that runs past the end of the file
  // cannot be told from a cut: it is reported as one, and nothing is
  // allocated for it: a child with a small address-space limit proves it.
#ifndef GROUNDED_TEST_ASAN
  std::string bytes = good;
  set_length(bytes, at, kLogMaxBodyBytes, ~kLogMaxBodyBytes);
  write_file(path("huge.log"), bytes);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    long pages = 0;
    std::ifstream("/proc/self/statm") >> pages;
    const rlim_t limit = static_cast<rlim_t>(pages) * ::sysconf(_SC_PAGESIZE) + (64u << 20);
    const rlimit lim{limit, limit};
    if (::setrlimit(RLIMIT_AS, &lim) != 0) ::_exit(3);
    try {
      auto reader = LogReader::open(path("huge.log"));
      if (!reader || !reader->next()) ::_exit(4);
      auto end = reader->next();
      const bool ok = end && !*end && reader->truncated() && reader->truncated_at_offset() == at;
      ::_exit(ok ? 0 : 5);
    } catch (const std::bad_alloc&) {
      ::_exit(6);
    }
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "3: setrlimit, 4: open/first record, 5: not a cut, 6: bad_alloc";
#endif
}

TEST_F(RecordLog, StructuralDamageNamesItsOffset) {
  std::vector<LogRecord> records = {make_record(0, 10), make_record(1, 10), make_record(2, 10)};
  const auto frames = write_log("s.log", records);
  const std::string good = read_file(path("s.log"));
  auto first_error = [&](const std::string& bytes) -> std::string {
    write_file(path("bad.log"), bytes);
    auto reader = LogReader::open(path("bad.log"));
    if (!reader) return "open: " + reader.error().message();
    for (;;) {
      auto r = reader->next();
      if (!r) return r.error().message();
      if (!*r) return "no error";
    }
  };
  // A frame cut out of the middle: the end frame's counts disagree.
  std::string missing = good;
  missing.erase(frames[1].first, frames[1].second - frames[1].first);
  const uint64_t end_at = frames[3].first - (frames[1].second - frames[1].first);
  EXPECT_EQ(first_error(missing), "corrupt log at byte offset " + std::to_string(end_at) +
                                      ": the end frame counts 3 records of 30 payload bytes, "
                                      "but the log holds 2 of 20");
  // Bytes after the end frame.
  EXPECT_EQ(first_error(good + "xyz"), "corrupt log at byte offset " +
                                           std::to_string(good.size()) +
                                           ": 3 bytes after the end frame");
  // A second header frame.
  std::string twice = good;
  twice.insert(frames[1].first, good.substr(16, frames[0].first - 16));
  EXPECT_EQ(first_error(twice),
            "corrupt log at byte offset " + std::to_string(frames[1].first) + ": a second header frame");
  // Garbage where a frame should start.
  std::string garbage = good;
  garbage.replace(frames[2].first, 4, "JUNK");
  EXPECT_EQ(first_error(garbage), "corrupt log at byte offset " + std::to_string(frames[2].first) +
                                      ": bad sync word 0x4B4E554A (the frame was not written here)");
}

TEST_F(RecordLog, KilledWriterLeavesEveryWholeRecordReadable) {
  const std::string log = path("killed.log");
  // Record i's payload size cycles through small and 1 MiB bodies, so the
  // kill may land inside a large write.
  auto size_of = [](uint64_t i) -> size_t { return i % 4 == 3 ? (1 << 20) + i : 100 + i % 50; };
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // Bounded even if the parent never kills it: 64 MiB, then wait; SIGALRM
    // ends it after 30 s.
    ::alarm(30);
    auto writer = LogWriter::create(log, test_header());
    if (!writer) ::_exit(2);
    for (uint64_t i = 0; writer->bytes_written() < (64u << 20); ++i)
      if (!writer->append(make_record(i, size_of(i)))) ::_exit(3);
    for (;;) ::pause();
  }
  // Let it write a few MiB, then kill it mid-stream.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  std::error_code ec;
  while (std::chrono::steady_clock::now() < deadline &&
         (!fs::exists(log, ec) || fs::file_size(log, ec) < (6u << 20)))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_EQ(::kill(child, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the writer stopped by itself: exit " << WEXITSTATUS(status);

  auto reader = LogReader::open(log);
  ASSERT_TRUE(reader) << reader.error().to_string();
  uint64_t i = 0;
  for (;; ++i) {
    auto r = reader->next();
    ASSERT_TRUE(r) << r.error().to_string();
    if (!*r) break;
    ASSERT_EQ(**r, make_record(i, size_of(i))) << "record " << i;
  }
  EXPECT_GT(i, 4u);
  EXPECT_FALSE(reader->complete());
  const uint64_t size = fs::file_size(log);
  if (reader->truncated()) {
    EXPECT_LT(reader->truncated_at_offset(), size);
  } else {
    EXPECT_EQ(reader->offset(), size);
  }
}

TEST_F(RecordLog, FailedWriteCutsThePartialFrameAndSticks) {
  // A file-size limit makes a write fail part-way (EFBIG) in a child.
  const std::string log = path("full_disk.log");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit lim{10000, 10000};
    if (::setrlimit(RLIMIT_FSIZE, &lim) != 0) ::_exit(100);
    auto writer = LogWriter::create(log, test_header());
    if (!writer) ::_exit(101);
    int appended = 0;
    Status failed;
    for (uint64_t i = 0; i < 10 && failed; ++i) {
      failed = writer->append(make_record(i, 3000));
      if (failed) ++appended;
    }
    if (failed) ::_exit(102);  // never hit the limit
    if (failed.error().message().find("write failed at byte offset") == std::string::npos)
      ::_exit(103);
    auto again = writer->append(make_record(0, 1));  // sticks, even for a small record
    if (again || again.error().message() != failed.error().message()) ::_exit(104);
    if (writer->close()) ::_exit(105);  // close reports it too
    ::_exit(appended);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  const int appended = WEXITSTATUS(status);
  ASSERT_LT(appended, 100) << "child check " << appended << " failed";
  EXPECT_EQ(appended, 3);  // header ~300 bytes + 3 frames of ~3070 bytes fit in 10000

  auto reader = LogReader::open(log);
  ASSERT_TRUE(reader) << reader.error().to_string();
  const auto back = read_all(*reader);
  ASSERT_EQ(back.size(), static_cast<size_t>(appended));
  for (int i = 0; i < appended; ++i) EXPECT_EQ(back[i], make_record(i, 3000));
  EXPECT_FALSE(reader->truncated());  // the partial frame was cut off
  EXPECT_FALSE(reader->complete());
  EXPECT_EQ(reader->offset(), fs::file_size(log));
}

TEST_F(RecordLog, ScanSummarisesACleanLog) {
  std::vector<LogRecord> records;
  for (uint64_t i = 0; i < 30; ++i) records.push_back(make_record(i, 4));
  records[10].timestamp_ns = -100'000'000;  // stream 1 goes backwards once
  write_log("scan.log", records);
  auto summary = scan_log(path("scan.log"));
  ASSERT_TRUE(summary) << summary.error().to_string();
  EXPECT_EQ(summary->records, 30u);
  EXPECT_EQ(summary->payload_bytes, 120u);
  EXPECT_TRUE(summary->complete);
  EXPECT_FALSE(summary->truncated);
  EXPECT_TRUE(summary->intact());
  EXPECT_EQ(summary->header, test_header());
  EXPECT_EQ(*summary->first_ns, -100'000'000);
  EXPECT_EQ(*summary->last_ns, 29 * 1'000'000 - 5'000'000);
  ASSERT_EQ(summary->streams.size(), 3u);
  const LogStreamSummary& audio = summary->streams[1];
  EXPECT_EQ(audio.stream, 1u);
  EXPECT_EQ(audio.name, "audio");
  EXPECT_EQ(audio.declared_type, "AudioBlock");
  EXPECT_EQ(audio.types, std::vector<std::string>{"AudioBlock"});
  EXPECT_EQ(audio.records, 10u);  // i = 1, 4, ..., 28
  EXPECT_EQ(audio.first_ns, 1'000'000 - 5'000'000);
  EXPECT_EQ(audio.last_ns, 28 * 1'000'000 - 5'000'000);
  EXPECT_EQ(audio.backwards, 1u);
  EXPECT_EQ(summary->streams[0].backwards, 0u);

  const std::string text = format_log_summary(*summary);
  EXPECT_NE(text.find("30 records"), std::string::npos) << text;
  EXPECT_NE(text.find("status: complete"), std::string::npos) << text;
  EXPECT_NE(text.find("stream 1 'audio': AudioBlock, 10 records, 40 bytes"), std::string::npos)
      << text;
  const auto json = log_summary_to_json(*summary);
  EXPECT_EQ(json["records"], 30);
  EXPECT_EQ(json["streams"][2]["name"], "labels");
  EXPECT_TRUE(json["corruptions"].empty());
}

TEST_F(RecordLog, ScanSkipsCorruptFramesAndReportsTheCut) {
  std::vector<LogRecord> records;
  for (uint64_t i = 0; i < 10; ++i) records.push_back(make_record(i, 20));
  const auto frames = write_log("dmg.log", records, /*close=*/false);
  std::string bytes = read_file(path("dmg.log"));
  bytes[frames[3].first + 20] ^= 1;                   // body of record 3
  bytes.replace(frames[6].first + 4, 4, "\xff\xff\xff\x7f");  // length of record 6
  bytes.resize(frames[9].second - 5);                  // cut inside record 9
  write_file(path("dmg.log"), bytes);

  auto summary = scan_log(path("dmg.log"));
  ASSERT_TRUE(summary) << summary.error().to_string();
  EXPECT_EQ(summary->records, 7u);  // 0-2, 4-5, 7-8
  EXPECT_FALSE(summary->complete);
  EXPECT_TRUE(summary->truncated);
  EXPECT_EQ(summary->truncated_at_offset, frames[9].first);
  EXPECT_FALSE(summary->intact());
  ASSERT_EQ(summary->corruptions.size(), 2u);
  EXPECT_EQ(summary->corruptions[0].offset, frames[3].first);
  EXPECT_EQ(summary->corruptions[0].resumed_at, frames[4].first);
  EXPECT_NE(summary->corruptions[0].message.find("CRC mismatch"), std::string::npos);
  EXPECT_EQ(summary->corruptions[1].offset, frames[6].first);
  EXPECT_EQ(summary->corruptions[1].resumed_at, frames[7].first);
  const std::string text = format_log_summary(*summary);
  EXPECT_NE(text.find("not closed by the writer, cut inside the frame at byte offset " +
                      std::to_string(frames[9].first) + ", 2 corrupt stretch(es)"),
            std::string::npos)
      << text;

  EXPECT_FALSE(scan_log(path("nothing.log")));
}

TEST_F(RecordLog, ResyncOverGarbageFindsTheNextFrame) {
  std::vector<LogRecord> records = {make_record(0, 10), make_record(1, 10)};
  const auto frames = write_log("g.log", records);
  std::string bytes = read_file(path("g.log"));
  // 100 KiB of 'G's (every byte a candidate sync word) before record 1.
  bytes.insert(frames[1].first, std::string(100 * 1024, 'G'));
  write_file(path("g.log"), bytes);
  auto reader = LogReader::open(path("g.log"));
  ASSERT_TRUE(reader);
  ASSERT_TRUE(reader->next());
  ASSERT_FALSE(reader->next());
  auto resumed = reader->resync();
  ASSERT_TRUE(resumed);
  ASSERT_TRUE(*resumed);
  EXPECT_EQ(**resumed, frames[1].first + 100 * 1024);
  auto r = reader->next();
  ASSERT_TRUE(r && *r);
  EXPECT_EQ(**r, records[1]);
  auto end = reader->next();
  ASSERT_TRUE(end);
  EXPECT_FALSE(*end);
  EXPECT_TRUE(reader->complete());  // counts are not checked after a resync
}

}  // namespace
}  // namespace grounded

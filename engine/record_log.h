// The record/replay log: an append-only file of framed, checksummed records
// (DESIGN.md "Record / replay"; docs/log-format.md is the user-facing twin of
// this comment).
//
// File layout, every integer little-endian:
//
//   offset  size  field
//   0       8     magic: 0x89 'G' 'R' 'L' 'O' 'G' 0x0D 0x0A  (the high-bit byte
//                 and the CR LF catch 7-bit and newline-translating copies)
//   8       4     u32 format version (kLogFormatVersion = 1)
//   12      4     u32 flags, 0 (reserved; a reader rejects any other value)
//   16      ...   frames: one header frame, then data frames, then (when the
//                 writer closed cleanly) one end frame
//
// Every frame:
//
//   +0      4     u32 sync word: 'G''H''D''R' header, 'G''R''E''C' data,
//                 'G''E''N''D' end  (as u32: 0x52444847, 0x43455247, 0x444E4547)
//   +4      4     u32 L, the body length in bytes, at most kLogMaxBodyBytes
//   +8      4     u32 ~L (bitwise complement of L): a corrupt length is told
//                 apart from a file cut inside the body
//   +12     4     u32 CRC-32 of the body (ISO-HDLC, as zlib/gzip/PNG; the
//                 check value of "123456789" is 0xCBF43926)
//   +16     L     body
//
// Header body: the header JSON object as UTF-8 text (nlohmann::json::dump()).
// The engine puts the expanded graph text, params, seed, versions and the
// recorded streams there; by convention "streams" is an array whose i-th
// element {"name": ..., "type": ...} describes stream index i (scan_log uses
// it to name streams; nothing else here depends on the header's content).
//
// Data body (ByteWriter encodings, engine/bytes.h):
//   u32 stream index
//   i64 timestamp, ns on the session clock
//   string meta.object, i64 meta.trial, string meta.behaviour,
//   string meta.block, string meta.modality
//   string payload type name
//   blob payload (u64 byte count + bytes), ending exactly at the body's end
// (a string is a u32 byte count then the bytes).
//
// End body: u64 number of data frames, u64 sum of their payload bytes.
//
// What a caller may rely on:
// - Each append() is one writev(2) of one whole frame, with nothing buffered
//   in user space, so a writer killed by SIGKILL leaves every appended frame
//   in the file (the page cache survives the process; use sync() against
//   power loss). A frame cut by the kill, a full disk or a crash is the last
//   thing in the file: the reader returns every whole record before it and
//   reports the cut.
// - The reader never crashes and never allocates from an unchecked length:
//   a body is read only once its length has matched its complement, is at
//   most kLogMaxBodyBytes and fits in the file. A bad sync word, length check
//   or CRC, or a body that does not decode, is an Error whose message names
//   the frame's byte offset.
// - Records come back in the order they were appended; nothing is reordered
//   or deduplicated (the engine appends in its deterministic order).
// - Neither class is thread-safe: one thread per writer or reader. Two
//   writers on one path are the caller's bug.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/metadata.h"
#include "engine/status.h"

namespace grounded {

inline constexpr uint32_t kLogFormatVersion = 1;
inline constexpr size_t kLogPreambleBytes = 16;
inline constexpr size_t kLogFrameHeaderBytes = 16;
// 1 GiB: far above any sensor payload (a 640x480 RGB frame is 0.9 MiB), far
// below what a corrupt length could ask for.
inline constexpr uint32_t kLogMaxBodyBytes = 1u << 30;

// CRC-32 (ISO-HDLC) of bytes, continuing from crc (0 to start).
uint32_t log_crc32(std::string_view bytes, uint32_t crc = 0);

struct LogRecord {
  uint32_t stream = 0;       // index into the header's stream list
  int64_t timestamp_ns = 0;  // session clock
  Metadata meta;
  std::string type;     // payload type name, e.g. "Matrix"
  std::string payload;  // the payload as serialised by the engine

  bool operator==(const LogRecord&) const = default;
};

class LogWriter {
 public:
  // Creates (or truncates) path and writes the preamble and header frame.
  // header must be a JSON object.
  static Expected<LogWriter> create(const std::string& path, const nlohmann::json& header);

  LogWriter(LogWriter&& other) noexcept;
  LogWriter& operator=(LogWriter&& other) noexcept;
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;
  // Closes the log (end frame, sync) if close() was not called; errors are
  // lost, so call close() to see them.
  ~LogWriter();

  // Appends one data frame. After any failed write the writer is failed and
  // every later call returns that error (a partial frame stays last in the
  // file; the writer tries to cut it off).
  Status append(const LogRecord& record);
  Status append(uint32_t stream, int64_t timestamp_ns, const Metadata& meta, std::string_view type,
                std::string_view payload);
  // fdatasync(2): the frames appended so far survive power loss.
  Status sync();
  // Appends the end frame, syncs and closes the file. A second close() is ok.
  Status close();

  const std::string& path() const { return path_; }
  uint64_t records_written() const { return records_; }
  uint64_t bytes_written() const { return offset_; }  // file size so far

 private:
  LogWriter(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}
  // Frames scratch_'s body prefix + tail and writes it with one writev(2).
  Status write_frame(uint32_t sync, std::string_view tail);
  Error io_error(const std::string& what, int err) const;
  void release();

  std::string path_;
  int fd_ = -1;
  uint64_t offset_ = 0;
  uint64_t records_ = 0;
  uint64_t payload_bytes_ = 0;
  std::optional<Error> failed_;
  std::string scratch_;  // reused frame buffer
};

class LogReader {
 public:
  // Opens path and checks the magic, version, flags and header frame. A file
  // cut inside its preamble or header is an error: it holds no records.
  static Expected<LogReader> open(const std::string& path);

  LogReader(LogReader&& other) noexcept;
  LogReader& operator=(LogReader&& other) noexcept;
  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;
  ~LogReader();

  const nlohmann::json& header() const { return header_; }
  uint32_t format_version() const { return version_; }

  // The next record; nullopt at the end of the records (the end frame, the
  // end of the file, or a cut: see truncated()). After an error every later
  // call returns the same error until resync().
  Expected<std::optional<LogRecord>> next();

  // Valid once next() has returned nullopt:
  // the file ends inside a frame (the writer was killed or the disk filled);
  bool truncated() const { return truncated_; }
  // where that last, incomplete frame starts (= end of the last whole one);
  uint64_t truncated_at_offset() const { return truncated_at_; }
  // the end frame was read: the writer closed the log.
  bool complete() const { return complete_; }

  // After next() returned an error: moves to the next frame after the bad
  // one whose sync word, length check, CRC and body are all valid, and
  // returns its offset; nullopt (and next() then returns nullopt) when there
  // is none. For `log info` and salvage; records between are lost.
  Expected<std::optional<uint64_t>> resync();

  const std::string& path() const { return path_; }
  uint64_t file_size() const { return file_size_; }
  // Offset of the frame next() reads next, and of the one it returned last.
  uint64_t offset() const { return offset_; }
  uint64_t last_record_offset() const { return last_record_offset_; }
  uint64_t records_read() const { return records_; }
  // The byte offset that next()'s last error names.
  uint64_t error_offset() const { return error_at_; }

 private:
  struct Frame;
  explicit LogReader(std::string path, int fd, uint64_t size);
  Status read_preamble_and_header();
  // Looks at the frame header at offset: ok, truncated, or an error.
  Expected<std::optional<Frame>> probe(uint64_t offset);
  // Checks the CRC of a probed frame's body and decodes it.
  Status read_body(const Frame& frame, LogRecord* record, std::string* text);
  Status read_end(const Frame& frame);
  Expected<std::string_view> view(uint64_t offset, size_t n);
  Status read_exact(uint64_t offset, char* dst, size_t n);
  Error corrupt(uint64_t offset, const std::string& problem) const;
  Error io_error(const std::string& what, int err) const;
  void release();

  std::string path_;
  int fd_ = -1;
  uint64_t file_size_ = 0;
  uint32_t version_ = 0;
  nlohmann::json header_;

  uint64_t offset_ = 0;
  uint64_t last_record_offset_ = 0;
  uint64_t records_ = 0;
  uint64_t payload_bytes_ = 0;
  bool done_ = false;
  bool truncated_ = false;
  uint64_t truncated_at_ = 0;
  bool complete_ = false;
  bool resynced_ = false;  // records were skipped: the end frame's counts no longer apply
  std::optional<Error> failed_;
  uint64_t error_at_ = 0;
  uint64_t resync_from_ = 0;

  // Read-ahead window over the file, so small frames cost no syscall each.
  std::string window_;
  uint64_t window_start_ = 0;
  size_t window_len_ = 0;
};

}  // namespace grounded

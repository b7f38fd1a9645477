// The log writer and reader; the format is documented in record_log.h.
#include "engine/record_log.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <utility>

#include "engine/bytes.h"

namespace grounded {
namespace {

constexpr char kMagic[8] = {'\x89', 'G', 'R', 'L', 'O', 'G', '\r', '\n'};
constexpr uint32_t kSyncHeader = 0x52444847;  // "GHDR"
constexpr uint32_t kSyncData = 0x43455247;    // "GREC"
constexpr uint32_t kSyncEnd = 0x444E4547;     // "GEND"
constexpr uint32_t kSyncs[] = {kSyncHeader, kSyncData, kSyncEnd};
// Read-ahead window: many small frames per pread(2); bodies larger than
// this are read straight into the record's payload.
constexpr size_t kWindowBytes = 256 * 1024;
// Room for a frame header, filled in once the body's length and CRC are known.
constexpr char kFrameHeaderPlaceholder[kLogFrameHeaderBytes] = {};

std::string hex32(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08X", v);
  return buf;
}

// Bytes of the body that precede the payload bytes.
uint64_t data_prefix_bytes(const Metadata& meta, std::string_view type) {
  return 4 + 8 + (4 + meta.object.size()) + 8 + (4 + meta.behaviour.size()) +
         (4 + meta.block.size()) + (4 + meta.modality.size()) + (4 + type.size()) + 8;
}

// Reads a data body up to and including the payload's byte count.
Expected<uint64_t> decode_data_prefix(ByteReader& in, LogRecord* rec) {
  auto stream = in.read_u32();
  if (!stream) return stream.error();
  auto ts = in.read_i64();
  if (!ts) return ts.error();
  auto object = in.read_string();
  if (!object) return object.error();
  auto trial = in.read_i64();
  if (!trial) return trial.error();
  auto behaviour = in.read_string();
  if (!behaviour) return behaviour.error();
  auto block = in.read_string();
  if (!block) return block.error();
  auto modality = in.read_string();
  if (!modality) return modality.error();
  auto type = in.read_string();
  if (!type) return type.error();
  auto payload_bytes = in.read_u64();
  if (!payload_bytes) return payload_bytes.error();
  rec->stream = *stream;
  rec->timestamp_ns = *ts;
  rec->meta.object = std::move(*object);
  rec->meta.trial = *trial;
  rec->meta.behaviour = std::move(*behaviour);
  rec->meta.block = std::move(*block);
  rec->meta.modality = std::move(*modality);
  rec->type = std::move(*type);
  return *payload_bytes;
}

uint32_t load_u32(const char* p) { return bytes_detail::load_le<uint32_t>(p); }

}  // namespace

uint32_t log_crc32(std::string_view bytes, uint32_t crc) {
  // zlib answers a null buffer with the initial value, not crc.
  if (bytes.empty()) return crc;
  return static_cast<uint32_t>(
      crc32_z(crc, reinterpret_cast<const Bytef*>(bytes.data()), bytes.size()));
}

// ---------------------------------------------------------------- writer

Expected<LogWriter> LogWriter::create(const std::string& path, const nlohmann::json& header) {
  if (!header.is_object()) return Error("log header must be a JSON object", {path});
  std::string text;
  try {
    text = header.dump();
  } catch (const nlohmann::json::exception& e) {
    // dump() throws on strings that are not valid UTF-8.
    return Error(std::string("log header cannot be written as JSON: ") + e.what(), {path});
  }
  if (text.size() > kLogMaxBodyBytes)
    return Error("log header of " + std::to_string(text.size()) + " bytes exceeds the limit", {path});

  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return Error(std::string("cannot create log: ") + std::strerror(errno), {path});
  LogWriter writer(path, fd);

  ByteWriter pre;
  pre.write_raw(kMagic, sizeof kMagic);
  pre.write_u32(kLogFormatVersion);
  pre.write_u32(0);  // flags
  pre.write_raw(kFrameHeaderPlaceholder, kLogFrameHeaderBytes);
  writer.scratch_ = pre.take();
  // The preamble rides in front of the header frame: one write for both.
  GROUNDED_RETURN_IF_ERROR(writer.write_frame(kSyncHeader, text));
  return writer;
}

LogWriter::LogWriter(LogWriter&& other) noexcept
    : path_(std::move(other.path_)),
      fd_(std::exchange(other.fd_, -1)),
      offset_(other.offset_),
      records_(other.records_),
      payload_bytes_(other.payload_bytes_),
      failed_(std::move(other.failed_)),
      scratch_(std::move(other.scratch_)) {}

LogWriter& LogWriter::operator=(LogWriter&& other) noexcept {
  if (this != &other) {
    release();
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
    offset_ = other.offset_;
    records_ = other.records_;
    payload_bytes_ = other.payload_bytes_;
    failed_ = std::move(other.failed_);
    scratch_ = std::move(other.scratch_);
  }
  return *this;
}

LogWriter::~LogWriter() { release(); }

void LogWriter::release() {
  if (fd_ >= 0) (void)close();
}

Status LogWriter::append(const LogRecord& record) {
  return append(record.stream, record.timestamp_ns, record.meta, record.type, record.payload);
}

Status LogWriter::append(uint32_t stream, int64_t timestamp_ns, const Metadata& meta,
                         std::string_view type, std::string_view payload) {
  if (fd_ < 0) return Error("append to a closed log", {path_});
  if (failed_) return *failed_;
  const uint64_t body = data_prefix_bytes(meta, type) + payload.size();
  if (body > kLogMaxBodyBytes)
    return Error("record of stream " + std::to_string(stream) + " at " +
                     std::to_string(timestamp_ns) + " ns: body of " + std::to_string(body) +
                     " bytes exceeds the log's limit of " + std::to_string(kLogMaxBodyBytes),
                 {path_});
  ByteWriter out(std::move(scratch_));
  out.clear();
  out.write_raw(kFrameHeaderPlaceholder, kLogFrameHeaderBytes);
  out.write_u32(stream);
  out.write_i64(timestamp_ns);
  out.write_string(meta.object);
  out.write_i64(meta.trial);
  out.write_string(meta.behaviour);
  out.write_string(meta.block);
  out.write_string(meta.modality);
  out.write_string(type);
  out.write_u64(payload.size());
  scratch_ = out.take();
  GROUNDED_RETURN_IF_ERROR(write_frame(kSyncData, payload));
  ++records_;
  payload_bytes_ += payload.size();
  return Status::ok();
}

// scratch_ holds [anything before the frame][16 bytes for the frame header]
// [body prefix]; `tail` is the rest of the body. One writev(2) for all.
Status LogWriter::write_frame(uint32_t sync, std::string_view tail) {
  const size_t frame_at = sync == kSyncHeader ? kLogPreambleBytes : 0;
  const size_t prefix = scratch_.size() - frame_at - kLogFrameHeaderBytes;
  const uint64_t length = prefix + tail.size();
  std::string_view prefix_bytes(scratch_.data() + frame_at + kLogFrameHeaderBytes, prefix);
  const uint32_t crc = log_crc32(tail, log_crc32(prefix_bytes));
  ByteWriter head;
  head.write_u32(sync);
  head.write_u32(static_cast<uint32_t>(length));
  head.write_u32(~static_cast<uint32_t>(length));
  head.write_u32(crc);
  std::memcpy(scratch_.data() + frame_at, head.data().data(), kLogFrameHeaderBytes);

  iovec iov[2] = {{scratch_.data(), scratch_.size()},
                  {const_cast<char*>(tail.data()), tail.size()}};
  int count = tail.empty() ? 1 : 2;
  iovec* next = iov;
  size_t left = scratch_.size() + tail.size();
  const size_t total = left;
  while (left > 0) {
    const ssize_t n = ::writev(fd_, next, count);
    if (n <= 0) {
      if (n < 0 && errno == EINTR) continue;
      const int err = n < 0 ? errno : ENOSPC;
      failed_ = io_error("write failed", err);
      // Cut the partial frame so the file ends at the last whole one; if
      // even that fails, the reader reports the cut.
      [[maybe_unused]] const int cut = ::ftruncate(fd_, static_cast<off_t>(offset_));
      return *failed_;
    }
    left -= static_cast<size_t>(n);
    // A short write (full disk, signal): go on from where it stopped.
    size_t done = static_cast<size_t>(n);
    while (count > 0 && done >= next->iov_len) {
      done -= next->iov_len;
      ++next;
      --count;
    }
    if (count > 0) {
      next->iov_base = static_cast<char*>(next->iov_base) + done;
      next->iov_len -= done;
    }
  }
  offset_ += total;
  return Status::ok();
}

Status LogWriter::sync() {
  if (fd_ < 0) return Error("sync of a closed log", {path_});
  if (failed_) return *failed_;
  // EINVAL: a pipe or device that cannot be synced; nothing to make durable.
  if (::fdatasync(fd_) != 0 && errno != EINVAL) {
    failed_ = io_error("fdatasync failed", errno);
    return *failed_;
  }
  return Status::ok();
}

Status LogWriter::close() {
  if (fd_ < 0) return Status::ok();
  Status status;
  if (failed_) {
    status = *failed_;
  } else {
    ByteWriter end;
    end.write_raw(kFrameHeaderPlaceholder, kLogFrameHeaderBytes);
    end.write_u64(records_);
    end.write_u64(payload_bytes_);
    scratch_ = end.take();
    status = write_frame(kSyncEnd, {});
    if (status) status = sync();
  }
  if (::close(fd_) != 0 && status) status = io_error("close failed", errno);
  fd_ = -1;
  return status;
}

Error LogWriter::io_error(const std::string& what, int err) const {
  return Error(what + " at byte offset " + std::to_string(offset_) + ": " + std::strerror(err),
               {path_});
}

// ---------------------------------------------------------------- reader

struct LogReader::Frame {
  uint64_t offset = 0;
  uint32_t sync = 0;
  uint32_t length = 0;
  uint32_t crc = 0;
  uint64_t end() const { return offset + kLogFrameHeaderBytes + length; }
};

Expected<LogReader> LogReader::open(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Error(std::string("cannot open log: ") + std::strerror(errno), {path});
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    return Error(std::string("cannot stat log: ") + std::strerror(err), {path});
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    return Error("not a regular file", {path});
  }
  LogReader reader(path, fd, static_cast<uint64_t>(st.st_size));
  GROUNDED_RETURN_IF_ERROR(reader.read_preamble_and_header());
  return reader;
}

LogReader::LogReader(std::string path, int fd, uint64_t size)
    : path_(std::move(path)), fd_(fd), file_size_(size) {}

LogReader::LogReader(LogReader&& other) noexcept { *this = std::move(other); }

LogReader& LogReader::operator=(LogReader&& other) noexcept {
  if (this != &other) {
    release();
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
    file_size_ = other.file_size_;
    version_ = other.version_;
    header_ = std::move(other.header_);
    offset_ = other.offset_;
    last_record_offset_ = other.last_record_offset_;
    records_ = other.records_;
    payload_bytes_ = other.payload_bytes_;
    done_ = other.done_;
    truncated_ = other.truncated_;
    truncated_at_ = other.truncated_at_;
    complete_ = other.complete_;
    resynced_ = other.resynced_;
    failed_ = std::move(other.failed_);
    error_at_ = other.error_at_;
    resync_from_ = other.resync_from_;
    window_ = std::move(other.window_);
    window_start_ = other.window_start_;
    window_len_ = other.window_len_;
  }
  return *this;
}

LogReader::~LogReader() { release(); }

void LogReader::release() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Status LogReader::read_preamble_and_header() {
  if (file_size_ == 0) return Error("empty file, not a grounded log", {path_});
  auto pre = view(0, std::min<uint64_t>(file_size_, kLogPreambleBytes));
  if (!pre) return pre.error();
  const size_t magic_bytes = std::min(pre->size(), sizeof kMagic);
  if (std::memcmp(pre->data(), kMagic, magic_bytes) != 0)
    return Error("not a grounded log (its first bytes are not the log magic)", {path_});
  if (pre->size() < kLogPreambleBytes)
    return Error("log cut off inside its " + std::to_string(kLogPreambleBytes) +
                     "-byte preamble (the file has " + std::to_string(file_size_) + " bytes)",
                 {path_});
  version_ = load_u32(pre->data() + 8);
  const uint32_t flags = load_u32(pre->data() + 12);
  if (version_ != kLogFormatVersion)
    return Error("log format version " + std::to_string(version_) +
                     " is not supported (this build reads version " +
                     std::to_string(kLogFormatVersion) + ")",
                 {path_});
  if (flags != 0) return Error("unknown flags " + hex32(flags) + " in the log preamble", {path_});

  const uint64_t at = kLogPreambleBytes;
  auto frame = file_size_ == at ? Expected<std::optional<Frame>>(std::nullopt) : probe(at);
  if (!frame) return frame.error();
  if (!*frame)
    return Error("log cut off inside its header frame at byte offset " + std::to_string(at) +
                     " (the file has " + std::to_string(file_size_) + " bytes)",
                 {path_});
  if ((*frame)->sync != kSyncHeader) return corrupt(at, "expected the header frame");
  std::string text;
  GROUNDED_RETURN_IF_ERROR(read_body(**frame, nullptr, &text));
  header_ = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (header_.is_discarded()) return corrupt(at, "the header is not valid JSON");
  if (!header_.is_object()) return corrupt(at, "the header is not a JSON object");
  offset_ = (*frame)->end();
  return Status::ok();
}

Expected<std::optional<LogRecord>> LogReader::next() {
  if (failed_) return *failed_;
  if (done_) return std::optional<LogRecord>();
  // at: the offset the error names; resync() searches from resync_from.
  auto fail = [&](Error e, uint64_t at, uint64_t resync_from) -> Expected<std::optional<LogRecord>> {
    failed_ = e;
    error_at_ = at;
    resync_from_ = resync_from;
    return e;
  };
  if (offset_ == file_size_) {
    done_ = true;
    return std::optional<LogRecord>();
  }
  auto frame = probe(offset_);
  if (!frame) return fail(frame.error(), offset_, offset_ + 1);
  if (!*frame) {
    done_ = truncated_ = true;
    truncated_at_ = offset_;
    return std::optional<LogRecord>();
  }
  const Frame& f = **frame;
  if (f.sync == kSyncHeader)
    return fail(corrupt(f.offset, "a second header frame"), f.offset, f.offset + 1);
  if (f.sync == kSyncEnd) {
    if (auto s = read_end(f); !s) return fail(s.error(), f.offset, f.offset + 1);
    if (f.end() != file_size_)
      return fail(corrupt(f.end(), std::to_string(file_size_ - f.end()) +
                                       " bytes after the end frame"),
                  f.end(), f.end());
    offset_ = f.end();
    done_ = complete_ = true;
    return std::optional<LogRecord>();
  }
  LogRecord record;
  if (auto s = read_body(f, &record, nullptr); !s) return fail(s.error(), f.offset, f.offset + 1);
  last_record_offset_ = f.offset;
  offset_ = f.end();
  ++records_;
  payload_bytes_ += record.payload.size();
  return std::optional<LogRecord>(std::move(record));
}

// The end frame's body, checked against what was read (unless resync()
// skipped records).
Status LogReader::read_end(const Frame& f) {
  std::string body;
  GROUNDED_RETURN_IF_ERROR(read_body(f, nullptr, &body));
  ByteReader in(body, f.offset + kLogFrameHeaderBytes, "end frame");
  auto records = in.read_u64();
  if (!records) return corrupt(f.offset, records.error().message());
  auto bytes = in.read_u64();
  if (!bytes) return corrupt(f.offset, bytes.error().message());
  if (auto s = in.expect_end(); !s) return corrupt(f.offset, s.error().message());
  if (!resynced_ && (*records != records_ || *bytes != payload_bytes_))
    return corrupt(f.offset, "the end frame counts " + std::to_string(*records) + " records of " +
                                 std::to_string(*bytes) + " payload bytes, but the log holds " +
                                 std::to_string(records_) + " of " +
                                 std::to_string(payload_bytes_));
  return Status::ok();
}

Expected<std::optional<LogReader::Frame>> LogReader::probe(uint64_t at) {
  const uint64_t left = file_size_ - at;
  auto head = view(at, std::min<uint64_t>(left, kLogFrameHeaderBytes));
  if (!head) return head.error();
  const size_t have = head->size();
  // The sync word first: a cut frame header still shows its first bytes.
  const size_t sync_bytes = std::min<size_t>(have, 4);
  const char* sync_ptr = head->data();
  const bool sync_ok = std::any_of(std::begin(kSyncs), std::end(kSyncs), [&](uint32_t s) {
    char bytes[4];
    bytes_detail::store_le(bytes, s);
    return std::memcmp(bytes, sync_ptr, sync_bytes) == 0;
  });
  if (!sync_ok) {
    char word[4] = {0, 0, 0, 0};
    std::memcpy(word, sync_ptr, sync_bytes);
    return corrupt(at, "bad sync word " + hex32(load_u32(word)) + " (the frame was not written here)");
  }
  if (have < kLogFrameHeaderBytes) return std::optional<Frame>();
  Frame f;
  f.offset = at;
  f.sync = load_u32(head->data());
  f.length = load_u32(head->data() + 4);
  const uint32_t check = load_u32(head->data() + 8);
  f.crc = load_u32(head->data() + 12);
  if (f.length != ~check)
    return corrupt(at, "length field " + hex32(f.length) + " does not match its check field " +
                           hex32(check));
  if (f.length > kLogMaxBodyBytes)
    return corrupt(at, "body length " + std::to_string(f.length) + " exceeds the limit of " +
                           std::to_string(kLogMaxBodyBytes));
  if (f.length > left - kLogFrameHeaderBytes) return std::optional<Frame>();
  return std::optional<Frame>(f);
}

// Exactly one of record (a data frame) and text (any frame's raw body) is set.
Status LogReader::read_body(const Frame& f, LogRecord* record, std::string* text) {
  const uint64_t body_at = f.offset + kLogFrameHeaderBytes;
  const auto crc_mismatch = [&](uint32_t computed) {
    return corrupt(f.offset, "CRC mismatch (stored " + hex32(f.crc) + ", computed " +
                                 hex32(computed) + ")");
  };
  const auto decode = [&](std::string_view body, LogRecord* out) -> Status {
    ByteReader in(body, body_at, "data frame body");
    auto payload_bytes = decode_data_prefix(in, out);
    if (!payload_bytes) return corrupt(f.offset, payload_bytes.error().message());
    if (*payload_bytes != in.remaining())
      return corrupt(f.offset, "payload of " + std::to_string(*payload_bytes) +
                                   " bytes does not end the body (" +
                                   std::to_string(in.remaining()) + " bytes left)");
    out->payload.assign(body.substr(in.position()));
    return Status::ok();
  };

  if (f.length <= kWindowBytes) {
    auto body = view(body_at, f.length);
    if (!body) return body.error();
    if (body->size() != f.length) return io_error("the file shrank while being read", 0);
    const uint32_t crc = log_crc32(*body);
    if (crc != f.crc) return crc_mismatch(crc);
    if (text) text->assign(*body);
    if (record) return decode(*body, record);
    return Status::ok();
  }

  // A large data body: decode the fields before the payload from the window
  // and read the payload straight into the record, then check the CRC of
  // both. Anything odd falls back to reading the whole body, so that a
  // corrupt frame is reported as a CRC mismatch, not as a decode error.
  if (record) {
    auto peek = view(body_at, kWindowBytes);
    if (!peek) return peek.error();
    ByteReader in(*peek, body_at);
    LogRecord out;
    auto payload_bytes = decode_data_prefix(in, &out);
    const size_t prefix = in.position();
    if (payload_bytes && prefix + *payload_bytes == f.length) {
      const size_t in_window = peek->size() - prefix;
      uint32_t crc = log_crc32(peek->substr(0, prefix));
      out.payload.resize(static_cast<size_t>(*payload_bytes));
      std::memcpy(out.payload.data(), peek->data() + prefix, in_window);
      GROUNDED_RETURN_IF_ERROR(read_exact(body_at + peek->size(), out.payload.data() + in_window,
                                          out.payload.size() - in_window));
      crc = log_crc32(out.payload, crc);
      if (crc != f.crc) return crc_mismatch(crc);
      *record = std::move(out);
      return Status::ok();
    }
  }
  std::string body(f.length, '\0');
  GROUNDED_RETURN_IF_ERROR(read_exact(body_at, body.data(), body.size()));
  const uint32_t crc = log_crc32(body);
  if (crc != f.crc) return crc_mismatch(crc);
  if (record) GROUNDED_RETURN_IF_ERROR(decode(body, record));
  if (text) *text = std::move(body);
  return Status::ok();
}

Expected<std::optional<uint64_t>> LogReader::resync() {
  if (!failed_) return Error("resync() without a failed next()", {path_});
  failed_.reset();
  resynced_ = true;
  for (uint64_t at = resync_from_; at + kLogFrameHeaderBytes <= file_size_;) {
    // The rest of the window if it holds `at`, else a fresh window there.
    const bool in_window = at >= window_start_ && at < window_start_ + window_len_;
    auto chunk = in_window ? Expected<std::string_view>(std::string_view(
                                 window_.data() + (at - window_start_), window_start_ + window_len_ - at))
                           : view(at, kWindowBytes);
    if (!chunk) return chunk.error();
    if (chunk->empty()) break;
    // Every sync word starts with 'G'.
    const void* hit = std::memchr(chunk->data(), 'G', chunk->size());
    if (!hit) {
      at += chunk->size();
      continue;
    }
    const uint64_t candidate = at + (static_cast<const char*>(hit) - chunk->data());
    at = candidate + 1;
    if (candidate + kLogFrameHeaderBytes > file_size_) break;
    auto frame = probe(candidate);
    if (!frame) continue;
    // A whole, valid frame header whose body runs past the end: the cut
    // last frame; next() reports it.
    if (!*frame || (*frame)->sync == kSyncEnd) {
      offset_ = candidate;
      return std::optional<uint64_t>(candidate);
    }
    if ((*frame)->sync != kSyncData) continue;
    LogRecord scratch;
    if (!read_body(**frame, &scratch, nullptr)) continue;
    offset_ = candidate;
    return std::optional<uint64_t>(candidate);
  }
  offset_ = file_size_;
  done_ = true;
  return std::optional<uint64_t>();
}

// A view of the file's bytes [at, at + n), n <= kWindowBytes; shorter only
// where the file ends.
Expected<std::string_view> LogReader::view(uint64_t at, size_t n) {
  if (at >= window_start_ && at + n <= window_start_ + window_len_)
    return std::string_view(window_.data() + (at - window_start_), n);
  if (window_.size() < kWindowBytes) window_.resize(kWindowBytes);
  window_start_ = at;
  window_len_ = 0;
  const size_t want = static_cast<size_t>(std::min<uint64_t>(kWindowBytes, file_size_ - at));
  while (window_len_ < want) {
    const ssize_t got = ::pread(fd_, window_.data() + window_len_, want - window_len_,
                                static_cast<off_t>(at + window_len_));
    if (got < 0) {
      if (errno == EINTR) continue;
      return io_error("read failed at byte offset " + std::to_string(at + window_len_), errno);
    }
    if (got == 0) break;  // the file shrank
    window_len_ += static_cast<size_t>(got);
  }
  return std::string_view(window_.data(), std::min(n, window_len_));
}

Status LogReader::read_exact(uint64_t at, char* dst, size_t n) {
  size_t done = 0;
  while (done < n) {
    const ssize_t got = ::pread(fd_, dst + done, n - done, static_cast<off_t>(at + done));
    if (got < 0) {
      if (errno == EINTR) continue;
      return io_error("read failed at byte offset " + std::to_string(at + done), errno);
    }
    if (got == 0) return io_error("the file shrank while being read", 0);
    done += static_cast<size_t>(got);
  }
  return Status::ok();
}

Error LogReader::corrupt(uint64_t at, const std::string& problem) const {
  return Error("corrupt log at byte offset " + std::to_string(at) + ": " + problem, {path_});
}

Error LogReader::io_error(const std::string& what, int err) const {
  return Error(err ? what + ": " + std::strerror(err) : what, {path_});
}

}  // namespace grounded

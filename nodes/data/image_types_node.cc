// Registers the image payload types (data/image.h): "Image" (BGR 8-bit) and
// "DepthImage" (CV_32F metres), with JSON summaries (sizes and value ranges,
// not pixels) and byte forms for the record/replay log.
//
// Byte form: u32 rows, u32 cols, i32 OpenCV type, then the pixels row by row
// (rows * cols * elemSize bytes, host byte order like every ByteWriter
// array). Decoding checks the type and that the byte count matches.
#include <cstring>

#include "engine/payload_type.h"
#include "nodes/data/image.h"
#include "nodes/data/serialize.h"

namespace grounded::data {

inline void encode_mat(ByteWriter& w, const cv::Mat& m) {
  w.write_u32(uint32_t(m.rows));
  w.write_u32(uint32_t(m.cols));
  w.write_i32(int32_t(m.type()));
  const cv::Mat c = m.isContinuous() ? m : m.clone();
  if (!c.empty()) w.write_raw(c.data, c.total() * c.elemSize());
}

inline Status decode_mat(ByteReader& r, cv::Mat& m, int expected_type, const char* what) {
  auto rows = r.read_u32();
  if (!rows) return rows.error();
  auto cols = r.read_u32();
  if (!cols) return cols.error();
  auto type = r.read_i32();
  if (!type) return type.error();
  if (*rows == 0 || *cols == 0) {
    m = cv::Mat();
    return {};
  }
  if (*type != expected_type) return r.error_here(std::string(what) + ": unexpected pixel type");
  if (*rows > 1u << 16 || *cols > 1u << 16) return r.error_here(std::string(what) + ": image larger than 65536 px");
  const size_t bytes = size_t(*rows) * *cols * CV_ELEM_SIZE(expected_type);
  if (bytes > r.remaining()) return r.error_here(std::string(what) + ": image shape larger than the payload");
  auto raw = r.read_raw(bytes, "pixels");
  if (!raw) return raw.error();
  m.create(int(*rows), int(*cols), expected_type);
  std::memcpy(m.data, raw->data(), bytes);
  return {};
}

inline void encode(ByteWriter& w, const Image& i) { encode_mat(w, i.bgr); }
inline Status decode(ByteReader& r, Image& i) { return decode_mat(r, i.bgr, CV_8UC3, "Image"); }
inline void encode(ByteWriter& w, const DepthImage& d) { encode_mat(w, d.metres); }
inline Status decode(ByteReader& r, DepthImage& d) { return decode_mat(r, d.metres, CV_32FC1, "DepthImage"); }

namespace {

nlohmann::json image_json(const void* p) {
  const cv::Mat& m = static_cast<const Image*>(p)->bgr;
  nlohmann::json out{{"width", m.cols}, {"height", m.rows}};
  if (!m.empty() && m.type() == CV_8UC3) {
    const cv::Scalar mean = cv::mean(m);
    out["mean_bgr"] = {mean[0], mean[1], mean[2]};
  }
  return out;
}

nlohmann::json depth_json(const void* p) {
  const cv::Mat& m = static_cast<const DepthImage*>(p)->metres;
  nlohmann::json out{{"width", m.cols}, {"height", m.rows}};
  if (m.empty() || m.type() != CV_32FC1) return out;
  const cv::Mat valid = m > 0.0f;
  const int n = cv::countNonZero(valid);
  out["missing"] = int64_t(m.total()) - n;
  if (n > 0) {
    double lo = 0, hi = 0;
    cv::minMaxLoc(m, &lo, &hi, nullptr, nullptr, valid);
    out["min_m"] = lo;
    out["max_m"] = hi;
  }
  return out;
}

}  // namespace
}  // namespace grounded::data

GROUNDED_REGISTER_TYPE(grounded::data::Image, "Image", [](grounded::PayloadType& t) {
  t.doc = "colour frame, BGR 8-bit (CV_8UC3)";
  t.to_json = grounded::data::image_json;
  grounded::data::add_serializer<grounded::data::Image>(t);
});
GROUNDED_REGISTER_TYPE(grounded::data::DepthImage, "DepthImage", [](grounded::PayloadType& t) {
  t.doc = "depth frame, CV_32F metres along the optical axis, 0 = missing";
  t.to_json = grounded::data::depth_json;
  grounded::data::add_serializer<grounded::data::DepthImage>(t);
});

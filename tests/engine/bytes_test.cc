#include "engine/bytes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace grounded {
namespace {

std::string hex(const std::string& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (unsigned char c : bytes) {
    out += digits[c >> 4];
    out += digits[c & 15];
  }
  return out;
}

TEST(ByteWriter, EncodesLittleEndianAsDocumented) {
  ByteWriter w;
  w.write_u32(0x01020304);
  w.write_i32(-2);
  w.write_u64(0x0102030405060708ull);
  w.write_f64(1.0);
  w.write_f32(-2.5f);
  w.write_string("ab");
  w.write_bool(true);
  w.write_vector(std::vector<uint32_t>{7});
  w.write_blob(std::string("\0x", 2));
  EXPECT_EQ(hex(w.data()),
            "04030201"                          // u32
            "feffffff"                          // i32 -2
            "0807060504030201"                  // u64
            "000000000000f03f"                  // f64 1.0
            "000020c0"                          // f32 -2.5
            "020000006162"                      // string "ab"
            "01"                                // bool
            "010000000000000007000000"          // vector<u32>{7}
            "02000000000000000078");            // blob "\0x"
}

TEST(ByteWriter, PatchOverwritesInPlace) {
  ByteWriter w;
  w.write_u32(0);
  w.write_u8(9);
  w.patch<uint32_t>(0, 0xAABBCCDD);
  EXPECT_EQ(hex(w.data()), "ddccbbaa09");
}

TEST(ByteReader, RoundTripsEveryTypeBitExactly) {
  const double nan_with_payload = std::bit_cast<double>(0x7FF800000000BEEFull);
  ByteWriter w;
  w.write_u8(200);
  w.write_bool(false);
  w.write_u32(std::numeric_limits<uint32_t>::max());
  w.write_i32(std::numeric_limits<int32_t>::min());
  w.write_u64(std::numeric_limits<uint64_t>::max());
  w.write_i64(std::numeric_limits<int64_t>::min());
  w.write_f32(std::numeric_limits<float>::denorm_min());
  w.write_f64(-0.0);
  w.write_f64(nan_with_payload);
  w.write_string(std::string("nul\0inside", 10));
  w.write_string("");
  w.write_blob("blob");
  w.write_vector(std::vector<double>{1.5, -2.25, 1e300});
  w.write_vector(std::vector<int64_t>{});
  w.write_vector(std::vector<float>{3.0f});
  w.write_strings({"x", "", "yz"});
  w.write_array(std::span<const int32_t>(std::vector<int32_t>{-1, 2}));

  ByteReader r(w.data());
  EXPECT_EQ(*r.read_u8(), 200);
  EXPECT_EQ(*r.read_bool(), false);
  EXPECT_EQ(*r.read_u32(), std::numeric_limits<uint32_t>::max());
  EXPECT_EQ(*r.read_i32(), std::numeric_limits<int32_t>::min());
  EXPECT_EQ(*r.read_u64(), std::numeric_limits<uint64_t>::max());
  EXPECT_EQ(*r.read_i64(), std::numeric_limits<int64_t>::min());
  EXPECT_EQ(*r.read_f32(), std::numeric_limits<float>::denorm_min());
  const double zero = *r.read_f64();
  EXPECT_TRUE(zero == 0.0 && std::signbit(zero));
  EXPECT_EQ(std::bit_cast<uint64_t>(*r.read_f64()), 0x7FF800000000BEEFull);
  EXPECT_EQ(*r.read_string(), std::string("nul\0inside", 10));
  EXPECT_EQ(*r.read_string_view(), "");
  EXPECT_EQ(*r.read_blob(), "blob");
  EXPECT_EQ(*r.read_vector<double>(), (std::vector<double>{1.5, -2.25, 1e300}));
  EXPECT_TRUE(r.read_vector<int64_t>()->empty());
  EXPECT_EQ(*r.read_vector<float>(), std::vector<float>{3.0f});
  EXPECT_EQ(*r.read_strings(), (std::vector<std::string>{"x", "", "yz"}));
  EXPECT_EQ(*r.read_array<int32_t>(2), (std::vector<int32_t>{-1, 2}));
  EXPECT_TRUE(r.at_end());
  EXPECT_TRUE(r.expect_end().is_ok());
}

TEST(ByteReader, UnderflowIsAnErrorNamingTheOffsetAndLeavesThePosition) {
  const std::string data("\x01\x02\x03", 3);
  ByteReader r(data, 100, "payload of stream 3");
  auto v = r.read_u32();
  ASSERT_FALSE(v);
  EXPECT_EQ(v.error().message(),
            "payload of stream 3: need 4 bytes for u32, only 3 left (at byte offset 100)");
  EXPECT_EQ(r.position(), 0u);
  EXPECT_FALSE(r.read_u64());
  EXPECT_FALSE(r.read_i64());
  EXPECT_FALSE(r.read_f64());
  EXPECT_FALSE(r.read_f32());
  EXPECT_FALSE(r.read_i32());
  EXPECT_FALSE(r.read_raw(4));
  EXPECT_EQ(r.position(), 0u);
  EXPECT_EQ(*r.read_u8(), 1);
  EXPECT_EQ(*r.read_u8(), 2);
  EXPECT_EQ(*r.read_u8(), 3);
  auto past = r.read_u8();
  ASSERT_FALSE(past);
  EXPECT_NE(past.error().message().find("at byte offset 103"), std::string::npos);

  ByteReader empty{std::string_view()};
  EXPECT_FALSE(empty.read_u8());
  EXPECT_FALSE(empty.read_string());
}

TEST(ByteReader, LengthPrefixesLongerThanTheDataAreErrorsNotAllocations) {
  // Counts that would ask for exabytes (or overflow count * size): each must
  // fail on the bound check before anything is reserved.
  for (uint64_t count : {uint64_t{5}, uint64_t{1} << 40, uint64_t{1} << 62,
                         std::numeric_limits<uint64_t>::max()}) {
    ByteWriter w;
    w.write_u64(count);
    w.write_u32(0);  // 4 bytes of "elements"
    ByteReader r1(w.data());
    EXPECT_FALSE(r1.read_vector<double>()) << count;
    EXPECT_EQ(r1.position(), 0u);
    ByteReader r2(w.data());
    EXPECT_FALSE(r2.read_blob()) << count;
    EXPECT_EQ(r2.position(), 0u);
    ByteReader r3(w.data());
    EXPECT_FALSE(r3.read_strings()) << count;
    ByteReader r4(w.data());
    EXPECT_FALSE(r4.read_array<uint64_t>(count)) << count;
  }
  ByteWriter s;
  s.write_u32(0xFFFFFFFF);
  s.write_raw("abc", 3);
  ByteReader r(s.data(), 0, "type name");
  auto str = r.read_string();
  ASSERT_FALSE(str);
  EXPECT_EQ(str.error().message(),
            "type name: need 4294967295 bytes for string bytes, only 3 left (at byte offset 4)");
  EXPECT_EQ(r.position(), 0u);
}

TEST(ByteReader, VectorOfStringsCutShortFailsWhole) {
  ByteWriter w;
  w.write_strings({"one", "two"});
  const std::string cut = w.data().substr(0, w.size() - 1);
  ByteReader r(cut);
  EXPECT_FALSE(r.read_strings());
  EXPECT_EQ(r.position(), 0u);
}

TEST(ByteReader, BoolOtherThanZeroOrOneIsAnError) {
  ByteReader r(std::string_view("\x02", 1));
  auto b = r.read_bool();
  ASSERT_FALSE(b);
  EXPECT_NE(b.error().message().find("bool byte is 2"), std::string::npos);
  EXPECT_EQ(r.position(), 0u);
}

TEST(ByteReader, ExpectEndReportsLeftoverBytes) {
  ByteReader r(std::string_view("abcd"), 10);
  ASSERT_TRUE(r.read_raw(1));
  auto s = r.expect_end();
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().message(), "3 unread bytes at the end (at byte offset 11)");
}

}  // namespace
}  // namespace grounded

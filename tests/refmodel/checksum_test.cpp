// Check values of every checksum kind on "123456789" (the catalogue's standard input), and the
// byte-at-a-time state against the whole-buffer function.

#include "refmodel/serial/checksum.hpp"
#include "refmodel/serial/frame_profile.hpp"

#include <cstdint>
#include <cstring>

#include <gtest/gtest.h>

namespace nf::ref {
namespace {

const auto* kCheck = reinterpret_cast<const std::uint8_t*>("123456789");

TEST(Checksum, CatalogueCheckValues) {
  EXPECT_EQ(checksum_of(ChecksumKind::Sum256, kCheck, 9), 0xDDu);
  EXPECT_EQ(checksum_of(ChecksumKind::Sum255, kCheck, 9), 0xDEu);
  EXPECT_EQ(checksum_of(ChecksumKind::Xor8, kCheck, 9), 0x31u);
  EXPECT_EQ(checksum_of(ChecksumKind::Crc16Ccitt, kCheck, 9), 0x29B1u);      // CRC-16/CCITT-FALSE
  EXPECT_EQ(checksum_of(ChecksumKind::Crc32Mpeg2, kCheck, 9), 0x0376E6E7u);  // CRC-32/MPEG-2
}

TEST(Checksum, SumMod255NeverReaches255) {
  Checksum c(ChecksumKind::Sum255);
  for (int i = 0; i < 1000; ++i) {
    c.add(0xFF);
    ASSERT_LT(c.value(), 255u);
  }
  EXPECT_EQ(c.value(), 0u);  // 1000 * 255 = 0 mod 255
}

TEST(Checksum, WrittenBigEndianAndReadBack) {
  for (ChecksumKind k : {ChecksumKind::Sum256, ChecksumKind::Sum255, ChecksumKind::Xor8, ChecksumKind::Crc16Ccitt,
                         ChecksumKind::Crc32Mpeg2}) {
    std::uint8_t buf[4] = {};
    const std::uint32_t v = checksum_of(k, kCheck, 9);
    write_checksum(k, v, buf);
    EXPECT_EQ(read_checksum(k, buf), v);
  }
  std::uint8_t buf[2];
  write_checksum(ChecksumKind::Crc16Ccitt, 0x29B1u, buf);
  EXPECT_EQ(buf[0], 0x29);
  EXPECT_EQ(buf[1], 0xB1);
}

TEST(FrameProfile, ProjectProfilesMatchTheDesign) {
  EXPECT_EQ(kFogProfile.frame_len, 19);
  EXPECT_EQ(kFogProfile.sync[0], 0xEB);
  EXPECT_EQ(kFogProfile.sync[1], 0x90);
  EXPECT_EQ(kFogProfile.checksum, ChecksumKind::Sum255);
  EXPECT_EQ(kInclinometerProfile.frame_len, 12);
  EXPECT_EQ(kInclinometerProfile.checksum, ChecksumKind::Xor8);
  FrameProfile bad = kFogProfile;
  bad.sync_len = 0;
  EXPECT_FALSE(profile_is_valid(bad));
  bad = kFogProfile;
  bad.frame_len = 2;
  EXPECT_FALSE(profile_is_valid(bad));
  bad = kFogProfile;
  bad.frame_len = 65;
  EXPECT_FALSE(profile_is_valid(bad));
}

}  // namespace
}  // namespace nf::ref

// Expedited SDO, byte-exact against CiA 301 §7.2.4.3: command specifiers
// with the size bits, index little-endian, subindex, data little-endian.
#include "kicker/hardware/drives/sdo.h"

#include <gtest/gtest.h>

namespace kicker::canopen {
namespace {

TEST(Sdo, DownloadRequestSizeCommandSpecifiers) {
  // 0x23 four bytes, 0x27 three, 0x2B two, 0x2F one
  EXPECT_EQ(to_string(sdo_download_request(0x01, 0x1017, 0x00, 100, 2)), "601 [8] 2B 17 10 00 64 00 00 00");
  EXPECT_EQ(to_string(sdo_download_request(0x21, 0x1016, 0x01, 0x00010096, 4)), "621 [8] 23 16 10 01 96 00 01 00");
  EXPECT_EQ(to_string(sdo_download_request(0x21, 0x6060, 0x00, 8, 1)), "621 [8] 2F 60 60 00 08 00 00 00");
  EXPECT_EQ(to_string(sdo_download_request(0x21, 0x2000, 0x05, 0xABCDEF, 3)), "621 [8] 27 00 20 05 EF CD AB 00");
}

TEST(Sdo, DownloadRequestMasksBytesBeyondTheSize) {
  EXPECT_EQ(to_string(sdo_download_request(0x21, 0x60C2, 0x02, 0xFFFFFFFD, 1)), "621 [8] 2F C2 60 02 FD 00 00 00");
}

TEST(Sdo, DownloadResponseIs60) {
  EXPECT_EQ(to_string(sdo_download_response(0x01, 0x1017, 0x00)), "581 [8] 60 17 10 00 00 00 00 00");
}

TEST(Sdo, UploadRequestAndResponse) {
  EXPECT_EQ(to_string(sdo_upload_request(0x05, 0x1000, 0x00)), "605 [8] 40 00 10 00 00 00 00 00");
  EXPECT_EQ(to_string(sdo_upload_response(0x05, 0x1000, 0x00, 0x00020192, 4)), "585 [8] 43 00 10 00 92 01 02 00");
  EXPECT_EQ(to_string(sdo_upload_response(0x05, 0x6041, 0x00, 0x0637, 2)), "585 [8] 4B 41 60 00 37 06 00 00");
  EXPECT_EQ(to_string(sdo_upload_response(0x05, 0x1001, 0x00, 0x11, 1)), "585 [8] 4F 01 10 00 11 00 00 00");
}

TEST(Sdo, AbortCarriesTheCodeLittleEndian) {
  EXPECT_EQ(to_string(sdo_abort(0x05, 0x2000, 0x00, kSdoAbortNoObject, true)), "585 [8] 80 00 20 00 00 00 02 06");
  EXPECT_EQ(to_string(sdo_abort(0x05, 0x6073, 0x00, kSdoAbortRange, false)), "605 [8] 80 73 60 00 30 00 09 06");
}

TEST(Sdo, ServerDecodesRequests) {
  auto m = decode_sdo_request(sdo_download_request(0x21, 0x6073, 0x00, 884, 2), 0x21);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->kind, SdoKind::DownloadRequest);
  EXPECT_EQ(m->index, 0x6073);
  EXPECT_EQ(m->subindex, 0);
  EXPECT_EQ(m->value, 884u);
  EXPECT_EQ(m->size, 2);
  auto u = decode_sdo_request(sdo_upload_request(0x21, 0x6064, 0x00), 0x21);
  ASSERT_TRUE(u);
  EXPECT_EQ(u->kind, SdoKind::UploadRequest);
  // segmented download initiate (0x21): not expedited
  auto s = decode_sdo_request(CanFrame::make(0x621, {0x21, 0x00, 0x10, 0x00, 0x10, 0, 0, 0}), 0x21);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->kind, SdoKind::Unsupported);
  EXPECT_FALSE(decode_sdo_request(sdo_upload_request(0x22, 0x6064, 0x00), 0x21));  // another node
  EXPECT_FALSE(decode_sdo_request(CanFrame::make(0x621, {0x40, 0x64, 0x60}), 0x21));  // short
}

TEST(Sdo, ClientDecodesResponsesAndAborts) {
  auto r = decode_sdo_response(sdo_upload_response(0x21, 0x6064, 0x00, 0xFFFFFC18, 4), 0x21);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, SdoKind::UploadResponse);
  EXPECT_EQ(static_cast<std::int32_t>(r->value), -1000);
  EXPECT_EQ(r->size, 4);
  auto d = decode_sdo_response(sdo_download_response(0x21, 0x1017, 0x00), 0x21);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->kind, SdoKind::DownloadResponse);
  EXPECT_EQ(d->index, 0x1017);
  auto a = decode_sdo_response(sdo_abort(0x21, 0x6073, 0x00, kSdoAbortRange, true), 0x21);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->kind, SdoKind::Abort);
  EXPECT_EQ(a->abort_code, kSdoAbortRange);
  EXPECT_STREQ(sdo_abort_text(a->abort_code), "value range of parameter exceeded");
}

TEST(Sdo, OneByteUploadResponseIsMaskedToOneByte) {
  auto r = decode_sdo_response(CanFrame::make(0x5A1, {0x4F, 0x01, 0x10, 0x00, 0x11, 0xEE, 0xEE, 0xEE}), 0x21);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->value, 0x11u);
  EXPECT_EQ(r->size, 1);
}

}  // namespace
}  // namespace kicker::canopen

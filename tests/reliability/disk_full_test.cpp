// Disk full: the data folder is an 8 MiB tmpfs holding a 4 MiB ballast file put there before
// the server starts. Uploads go on until one gets 507 with the JSON error body; then every scan
// answered 201 is still whole, reads keep working, the refused upload keeps getting 507 (not 5xx
// of another kind), other uploads get 507 or are stored whole, and once the ballast is deleted
// uploads succeed again. The database passes
// integrity_check after the server stops. Mounting needs root (CAP_SYS_ADMIN): without it the
// test skips.
#include <gtest/gtest.h>
#include <sys/mount.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <vector>

#include "http_util.h"
#include "reliability_util.h"
#include "server_process.h"
#include "suite_server.h"

namespace affmap::rtest {
namespace {

constexpr char kTmpfsOptions[] = "size=8m";
constexpr size_t kBallastBytes = 4u << 20;
constexpr int kMaxUploads = 600;  ///< a bound: 8 MiB is full long before
constexpr char kMap[] = "disk-full";

class DiskFullTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (auto missing = itest::MissingBinaryMessage(); !missing.empty()) GTEST_FAIL() << missing;
    if (mount("tmpfs", process_.data_dir().c_str(), "tmpfs", 0, kTmpfsOptions) != 0) {
      GTEST_SKIP() << "cannot mount a tmpfs on " << process_.data_dir() << " ("
                   << std::strerror(errno) << "): the disk-full test needs root";
    }
    mounted_ = true;
    ballast_ = process_.data_dir() + "/ballast.bin";
    std::ofstream(ballast_, std::ios::binary) << std::string(kBallastBytes, '\x5a');
    ASSERT_EQ(std::filesystem::file_size(ballast_), kBallastBytes);
  }
  void TearDown() override {
    if (process_.running()) process_.Kill();
    if (mounted_ && umount2(process_.data_dir().c_str(), MNT_DETACH) != 0) {
      ADD_FAILURE() << "umount " << process_.data_dir() << ": " << std::strerror(errno);
    }
  }

  /// One upload of scene variant i; a 201 is added to acked_.
  httplib::Result Upload(httplib::Client& client, int i) {
    const itest::BoxScene scene = VariedScene(i);
    auto res =
        itest::UploadScan(client, kMap, itest::BoxScenePcd(scene, itest::PcdEncoding::kBinary),
                          itest::BoxSceneMeta(scene, "full-" + std::to_string(i)));
    if (res && res->status == 201) acked_.push_back(AckFromBody(itest::BodyJson(res), kMap, scene));
    return res;
  }

  void ExpectAckedWhole(httplib::Client& client, const char* when) {
    for (const AckedScan& scan : acked_) EXPECT_TRUE(ScanIsWhole(client, scan)) << when;
    size_t listed = 0;
    EXPECT_TRUE(MapHasNoHalfWrittenScan(client, kMap, &listed)) << when;
    EXPECT_EQ(listed, acked_.size()) << when << ": stored scans other than those answered 201";
  }

  itest::ServerProcess process_;
  bool mounted_ = false;
  std::string ballast_;
  std::vector<AckedScan> acked_;
};

TEST_F(DiskFullTest, UploadsGet507ThenRecoverWhenSpaceReturns) {
  const auto started = process_.Start({});
  ASSERT_TRUE(started.serving) << started.message;
  auto client = process_.Client();
  int uploads = 0;
  std::optional<httplib::Result> last;
  for (; uploads < kMaxUploads; ++uploads) {
    last.emplace(Upload(*client, uploads));
    ASSERT_TRUE(*last) << "no answer to upload " << uploads << "\nstderr:\n"
                       << process_.StderrText();
    if ((*last)->status != 201) break;
  }
  ASSERT_TRUE(last.has_value());
  ASSERT_TRUE(itest::IsError(*last, 507, "insufficient_storage"))
      << "after " << acked_.size() << " scans stored";
  ASSERT_FALSE(acked_.empty()) << "the very first upload found the disk full";
  std::cout << "[ full     ] upload " << uploads << " got 507 after " << acked_.size()
            << " scans were stored: " << itest::BodyJson(*last).dump() << "\n";

  // Full: reads go on, the stored scans are whole, the same upload gets 507 again. The scenes
  // vary in size, so another may still fit in what is left: it gets 507 or is stored (and then
  // checked whole with the rest), nothing else.
  auto health = client->Get("/healthz");
  EXPECT_TRUE(health && health->status == 200) << itest::Describe(health);
  for (const char* path : {"/v1/maps", "/v1/maps/disk-full/candidates?affordance=liftable",
                           "/v1/maps/disk-full/objects", "/v1/maps/disk-full/tree"}) {
    auto res = client->Get(path);
    EXPECT_TRUE(res && res->status == 200) << path << ": " << itest::Describe(res);
  }
  ExpectAckedWhole(*client, "while the disk is full");
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(itest::IsError(Upload(*client, uploads), 507, "insufficient_storage"))
        << "upload " << uploads << " again while full, try " << i;
  }
  const size_t stored_before_others = acked_.size();
  for (int i = 0; i < 3; ++i) {
    const auto other = Upload(*client, uploads + 1 + i);
    EXPECT_TRUE(itest::IsError(other, 507, "insufficient_storage") ||
                itest::IsJson(other, 201, "scan_created.schema.json"))
        << "a different upload while full: " << itest::Describe(other);
  }
  std::cout << "[ full     ] " << acked_.size() - stored_before_others
            << " of 3 different uploads stored while full\n";

  // Space returns: the next upload is stored.
  ASSERT_TRUE(std::filesystem::remove(ballast_));
  const size_t before = acked_.size();
  auto again = Upload(*client, uploads + 10);
  EXPECT_TRUE(itest::IsJson(again, 201, "scan_created.schema.json"))
      << "first upload after freeing " << kBallastBytes << " bytes";
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(itest::IsJson(Upload(*client, uploads + 11 + i), 201, "")) << "upload " << i;
  }
  std::cout << "[ recover  ] " << acked_.size() - before << " of 4 uploads stored after the ballast"
            << " was deleted\n";
  ExpectAckedWhole(*client, "after space returned");
  EXPECT_EQ(process_.Stop(), 0) << process_.StderrText();
  EXPECT_EQ(IntegrityCheck(process_.data_dir() + "/affmap.db"), "ok");

  // And after a restart on the same (now roomier) disk everything is still there.
  ASSERT_TRUE(process_.Restart().serving) << process_.StderrText();
  auto after = process_.Client();
  ExpectAckedWhole(*after, "after a restart");
  EXPECT_EQ(process_.Stop(), 0) << process_.StderrText();
}

}  // namespace
}  // namespace affmap::rtest

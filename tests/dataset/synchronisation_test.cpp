#include "dataset/synchronisation.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "util/error.hpp"

namespace mvreid {
namespace {

CameraStream stream(const std::string& cam, const std::vector<double>& times) {
  CameraStream s;
  s.camera = cam;
  for (double t : times) s.frames.push_back({t, cam + "_" + std::to_string(static_cast<int>(std::lround(t * 1000)))});
  return s;
}

TEST(Synchronisation, NearestFramesWithinTolerance) {
  // Reference at 10 Hz; B lags 12 ms; C jitters and misses a frame.
  const auto a = stream("A", {0.0, 0.1, 0.2, 0.3});
  const auto b = stream("B", {0.012, 0.112, 0.212, 0.312});
  const auto c = stream("C", {-0.01, 0.095, 0.39, 0.31});
  SyncOptions o;
  o.tolerance = 0.03;
  o.targetRate = 0;
  const SyncResult r = synchroniseStreams({a, b, c}, o);
  // t=0.2: nearest C frame is 0.31 or 0.095 (both > 0.03 away): dropped.
  ASSERT_EQ(r.framesets.size(), 3u);
  EXPECT_EQ(r.droppedSpread, 1u);
  EXPECT_EQ(r.referenceFrames, 4u);
  EXPECT_EQ(r.framesets[0].images.at("A"), "A_0");
  EXPECT_EQ(r.framesets[0].images.at("B"), "B_12");
  EXPECT_EQ(r.framesets[0].images.at("C"), "C_-10");
  EXPECT_EQ(r.framesets[1].images.at("C"), "C_95");
  EXPECT_DOUBLE_EQ(r.framesets[2].timestamp, 0.3);
  EXPECT_EQ(r.framesets[2].images.at("C"), "C_310");
  for (std::size_t i = 0; i < r.framesets.size(); ++i) EXPECT_EQ(r.framesets[i].index, static_cast<int>(i));
}

TEST(Synchronisation, SubsamplesToTargetRate) {
  std::vector<double> ta, tb;
  for (int i = 0; i < 300; ++i) {  // 10 s at 30 fps, B offset by 5 ms
    ta.push_back(i / 30.0);
    tb.push_back(i / 30.0 + 0.005);
  }
  SyncOptions o;
  o.targetRate = 2.0;
  const SyncResult r = synchroniseStreams({stream("A", ta), stream("B", tb)}, o);
  ASSERT_EQ(r.framesets.size(), 20u);  // 0, 0.5, ..., 9.5
  for (std::size_t i = 1; i < r.framesets.size(); ++i)
    EXPECT_NEAR(r.framesets[i].timestamp - r.framesets[i - 1].timestamp, 0.5, 1.0 / 30 + 1e-9);
  EXPECT_EQ(r.droppedRate, 280u);
}

TEST(Synchronisation, ReferenceCameraChoice) {
  const auto a = stream("A", {0.0, 0.05, 0.10, 0.15});
  const auto b = stream("B", {0.01, 0.11});
  SyncOptions o;
  o.reference = "B";
  o.targetRate = 0;
  const SyncResult r = synchroniseStreams({a, b}, o);
  ASSERT_EQ(r.framesets.size(), 2u);
  EXPECT_EQ(r.framesets[0].images.at("A"), "A_0");
  EXPECT_EQ(r.framesets[1].images.at("A"), "A_100");
}

TEST(Synchronisation, UnsynchronisableIsAnError) {
  SyncOptions o;
  o.tolerance = 0.01;
  try {
    synchroniseStreams({stream("A", {0.0, 1.0}), stream("B", {0.5, 1.5})}, o);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unsynchronisable"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0.5 s"), std::string::npos) << e.what();
  }
}

TEST(Synchronisation, BadStreams) {
  EXPECT_THROW(synchroniseStreams({}), Error);
  EXPECT_THROW(synchroniseStreams({stream("A", {0.0}), stream("B", {})}), Error);
  EXPECT_THROW(synchroniseStreams({stream("A", {0.0}), stream("A", {0.0})}), Error);
  EXPECT_THROW(synchroniseStreams({stream("A", {0.0, 0.0})}), Error);
  SyncOptions o;
  o.reference = "Z";
  EXPECT_THROW(synchroniseStreams({stream("A", {0.0})}, o), Error);
  SyncOptions rate;
  rate.targetRate = std::nan("");
  EXPECT_THROW(synchroniseStreams({stream("A", {0.0})}, rate), Error);
  rate.targetRate = 0.0;  // every matched set
  EXPECT_EQ(synchroniseStreams({stream("A", {0.0, 0.1})}, rate).framesets.size(), 2u);
}

TEST(Synchronisation, UnsortedInputIsSorted) {
  SyncOptions o;
  o.targetRate = 0;
  const SyncResult r = synchroniseStreams({stream("A", {0.2, 0.0, 0.1}), stream("B", {0.1, 0.2, 0.0})}, o);
  ASSERT_EQ(r.framesets.size(), 3u);
  EXPECT_DOUBLE_EQ(r.framesets[0].timestamp, 0.0);
  EXPECT_EQ(r.framesets[1].images.at("B"), "B_100");
}

}  // namespace
}  // namespace mvreid

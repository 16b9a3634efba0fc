// POC labels: parsing and formatting agree.
#include "catalog/motion_label.h"

#include <gtest/gtest.h>

#include "engine/error.h"

namespace pocsynth::catalog {
namespace {

TEST(CatalogMotionLabel, ParsesTheContractLabels) {
  EXPECT_EQ(ParseMotionLabel("3T"), (MotionType{3, 0}));
  EXPECT_EQ(ParseMotionLabel("3R"), (MotionType{0, 3}));
  EXPECT_EQ(ParseMotionLabel("1T2R"), (MotionType{1, 2}));
  EXPECT_EQ(ParseMotionLabel("3T1R"), (MotionType{3, 1}));
  EXPECT_EQ(ParseMotionLabel("0"), (MotionType{0, 0}));
  EXPECT_EQ(ParseMotionLabel("2t1r"), (MotionType{2, 1}));
  EXPECT_EQ(ParseMotionLabel("0T3R"), (MotionType{0, 3}));
  // The literature's other order (issue 26: 2R1T as often as 1T2R).
  EXPECT_EQ(ParseMotionLabel("2R1T"), (MotionType{1, 2}));
  EXPECT_EQ(ParseMotionLabel("1R3T"), (MotionType{3, 1}));
  EXPECT_EQ(ParseMotionLabel("2r1t"), (MotionType{1, 2}));
}

TEST(CatalogMotionLabel, RoundTripsEveryMotion) {
  for (int t = 0; t <= 3; ++t) {
    for (int r = 0; r <= 3; ++r) {
      EXPECT_EQ(ParseMotionLabel(FormatMotionLabel(t, r)), (MotionType{t, r}));
    }
  }
  EXPECT_EQ(FormatMotionLabel(0, 0), "0");
  EXPECT_EQ(FormatMotionLabel(1, 2), "1T2R");
}

TEST(CatalogMotionLabel, RejectsMalformedLabels) {
  for (const char* bad : {"", "T", "4T", "3", "3X", "1R2R", "3T3T", "3T1R1R", "1R2T1T", "-1T", "3T "}) {
    EXPECT_THROW(ParseMotionLabel(bad), Error) << bad;
  }
  try {
    ParseMotionLabel("4T");
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("bad POC label '4T'"), std::string::npos);
  }
}

}  // namespace
}  // namespace pocsynth::catalog

// Label placement (label_placement.h): a free label goes to the right of its anchor; labels
// crowded at an edge or on one spot stay inside the bounds and apart; a label avoids obstacles
// when it can.
#include "arena/report/label_placement.h"

#include <gtest/gtest.h>

namespace arena {
namespace {

const LabelBox kBounds{0, 0, 400, 300};

void expect_inside_and_apart(const std::vector<LabelBox>& boxes) {
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    EXPECT_TRUE(inside(boxes[i], kBounds)) << "label " << i;
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_EQ(overlap_area(boxes[i], boxes[j]), 0.0) << "labels " << j << " and " << i;
  }
}

TEST(LabelPlacementTest, AFreeLabelGoesRightOfItsAnchor) {
  const auto boxes = place_labels({{100, 100, 10, 50, 16, 3}}, kBounds, {});
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_EQ(boxes[0].x, 113.0);
  EXPECT_EQ(boxes[0].y, 92.0);
}

TEST(LabelPlacementTest, LabelsAtTheEdgeStayInsideAndApart) {
  std::vector<LabelRequest> requests;
  for (int i = 0; i < 8; ++i) requests.push_back({398, 2.0 + 8 * i, 10, 140, 16, 3});
  expect_inside_and_apart(place_labels(requests, kBounds, {}));
}

TEST(LabelPlacementTest, TenLabelsOnOneSpotStayInsideAndApart) {
  std::vector<LabelRequest> requests(10, LabelRequest{200, 150, 10, 90, 16, 3});
  expect_inside_and_apart(place_labels(requests, kBounds, {}));
}

TEST(LabelPlacementTest, ALabelAvoidsAnObstacleOnItsRight) {
  const LabelBox robot{112, 80, 40, 40};
  const auto boxes = place_labels({{100, 100, 10, 50, 16, 3}}, kBounds, {robot});
  EXPECT_EQ(overlap_area(boxes[0], robot), 0.0);
  EXPECT_LT(boxes[0].x + boxes[0].w, 100.0) << "it goes to the left, the next choice";
}

}  // namespace
}  // namespace arena

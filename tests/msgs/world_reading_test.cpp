// The one reading of the world: the `walls` parameter, disc and box tables and the obstacle
// inputs, each with its rule for a bad value.
#include "components/msgs/world_reading.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace cohort::msgs {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(WorldReading, WallsNameTheFieldOrNothing) {
  Builder none("t");
  EXPECT_FALSE(walls_param(none));
  EXPECT_TRUE(none.problems().empty());
  ASSERT_TRUE(none.schema().param("walls"));

  Builder field("t", {{"walls", std::vector<double>{-6, -4, 6, 4}}});
  const std::optional<Field> f = walls_param(field);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->x_min, -6);
  EXPECT_EQ(f->y_min, -4);
  EXPECT_EQ(f->x_max, 6);
  EXPECT_EQ(f->y_max, 4);
  EXPECT_TRUE(field.problems().empty());

  for (const auto& bad : {std::vector<double>{-6, -4, 6}, std::vector<double>{6, -4, -6, 4}}) {
    Builder b("t", {{"walls", bad}});
    EXPECT_FALSE(walls_param(b));
    ASSERT_EQ(b.problems().size(), 1u);
    EXPECT_EQ(b.problems()[0].param, "walls");
  }
}

TEST(WorldReading, TableRowsOfNoSizeAreOneProblem) {
  Builder b("t");
  const std::vector<Disc> discs = disc_rows(b, "obstacles", Table{{1, 2, 0.5}, {0, 0, 0}, {3, 4, -1}});
  ASSERT_EQ(discs.size(), 1u);
  EXPECT_EQ(discs[0].center.x, 1);
  EXPECT_EQ(discs[0].center.y, 2);
  EXPECT_EQ(discs[0].radius, 0.5);
  const std::vector<Box> boxes = box_rows(b, "boxes", Table{{1, 2, 0.4, 0.6, 0.3}, {0, 0, 1, 0, 0}});
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_EQ(boxes[0].size_x, 0.4);
  EXPECT_EQ(boxes[0].size_y, 0.6);
  EXPECT_EQ(boxes[0].theta, 0.3);
  ASSERT_EQ(b.problems().size(), 2u);
  EXPECT_EQ(b.problems()[0].param, "obstacles");
  EXPECT_EQ(b.problems()[1].param, "boxes");
}

TEST(WorldReading, BadObstaclesAreLeftOutWithOneWarningAStep) {
  const char* what = "test: obstacle left out";
  Obstacles discs;
  discs.discs.push_back({{1, 1}, 0.3});
  discs.discs.push_back({{kNaN, 0}, 0.3});
  discs.discs.push_back({{0, 0}, kInf});
  discs.discs.push_back({{0, 0}, -0.1});
  discs.discs.push_back({{2, 2}, 0});  // a point: usable
  Boxes boxes;
  boxes.items.push_back({{0, 0}, 1, 1, kNaN});
  boxes.items.push_back({{0, 0}, -1, 1, 0});
  boxes.items.push_back({{3, 3}, 1, 2, 0.5});
  const ComponentSchema schema;
  Context ctx(schema, 1);
  const UsableObstacles o = usable_obstacles(&discs, &boxes, ctx, what);
  ASSERT_EQ(o.discs.size(), 2u);
  EXPECT_EQ(o.discs[0].center.x, 1);
  EXPECT_EQ(o.discs[1].center.x, 2);
  ASSERT_EQ(o.boxes.size(), 1u);
  EXPECT_EQ(o.boxes[0].size_y, 2);
  EXPECT_TRUE(o.left_out);
  ASSERT_EQ(ctx.warnings().size(), 1u);
  EXPECT_EQ(ctx.warnings()[0].count, 1u);

  const UsableObstacles none = usable_obstacles(nullptr, nullptr, ctx, what);
  EXPECT_TRUE(none.discs.empty() && none.boxes.empty());
  EXPECT_FALSE(none.left_out);
  EXPECT_EQ(ctx.warnings()[0].count, 1u) << "good input counts no further warning";
}

}  // namespace
}  // namespace cohort::msgs

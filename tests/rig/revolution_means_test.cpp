// The revolution means (resolved/settling.hpp: RevolutionMeans), which the rig's thrusts and
// torques and the spin-up's lift are averaged by, on synthetic signals whose revolution means
// are known exactly: a ramp (the mean of steps k s + 1 .. (k + 1) s is k s + (s + 1) / 2) and a
// pattern repeating each revolution (its mean every time), all in whole numbers, so exact.

#include "resolved/settling.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace {

using flight::resolved::RevolutionMeans;

TEST(RevolutionMeans, EachClosedRevolutionGivesEachSignalsExactMeanOverItsSteps) {
  const long steps = 4;  // per revolution
  const std::vector<double> pattern{3.0, -1.0, 10.0, 0.0};  // mean 3
  RevolutionMeans r(2, steps);
  std::vector<long> closed_at;
  for (long n = 1; n <= 3 * steps + 2; ++n) {  // three revolutions and two steps of a fourth
    const std::vector<double> values{static_cast<double>(n), pattern[static_cast<std::size_t>((n - 1) % steps)]};
    if (r.add(values)) closed_at.push_back(n);
  }
  EXPECT_EQ(closed_at, (std::vector<long>{4, 8, 12}));
  EXPECT_EQ(r.revolutions(), 3);
  EXPECT_EQ(r.means(0), (std::vector<double>{2.5, 6.5, 10.5}));  // the unfinished fourth not among them
  EXPECT_EQ(r.means(1), (std::vector<double>{3.0, 3.0, 3.0}));
}

TEST(RevolutionMeans, OneStepPerRevolutionIsEveryStepsValue) {
  RevolutionMeans r(1, 1);
  for (const double x : {5.0, -2.0, 0.25}) EXPECT_TRUE(r.add(std::vector<double>{x}));
  EXPECT_EQ(r.means(0), (std::vector<double>{5.0, -2.0, 0.25}));
}

TEST(RevolutionMeans, RestoredMeansGoOnAsTheUninterruptedOnes) {
  const long steps = 3;
  RevolutionMeans whole(2, steps);
  for (long n = 1; n <= 3 * steps; ++n) whole.add(std::vector<double>{static_cast<double>(n), 1.0});
  RevolutionMeans resumed(2, steps);
  resumed.restore({{2.0, 5.0}, {1.0, 1.0}});  // the first two revolutions, as a checkpoint has them
  EXPECT_EQ(resumed.revolutions(), 2);
  for (long n = 2 * steps + 1; n <= 3 * steps; ++n) resumed.add(std::vector<double>{static_cast<double>(n), 1.0});
  EXPECT_EQ(resumed.means(0), whole.means(0));
  EXPECT_EQ(resumed.means(1), whole.means(1));
  EXPECT_THROW(resumed.restore({{1.0}}), std::invalid_argument);              // one signal of two
  EXPECT_THROW(resumed.restore({{1.0, 2.0}, {1.0}}), std::invalid_argument);  // rows of two lengths
  resumed.add(std::vector<double>{1.0, 1.0});
  EXPECT_THROW(resumed.restore({{1.0}, {1.0}}), std::logic_error);  // a revolution under way
}

TEST(RevolutionMeans, RefusesNoSignalsNoStepsAndAWrongNumberOfValues) {
  EXPECT_THROW(RevolutionMeans(0, 4), std::invalid_argument);
  EXPECT_THROW(RevolutionMeans(1, 0), std::invalid_argument);
  RevolutionMeans r(2, 4);
  EXPECT_THROW(r.add(std::vector<double>{1.0}), std::invalid_argument);
  EXPECT_THROW(r.means(2), std::out_of_range);
}

}  // namespace

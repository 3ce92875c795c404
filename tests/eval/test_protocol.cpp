#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/errors.hpp"
#include "eval/protocol.hpp"

using namespace cp;
using namespace cp::eval;

TEST(Protocol, PathsAreThePapers) {
  const Path straight = protocolPath("straight");
  EXPECT_NEAR(straight.length(), M_PI, 1e-9);
  const Path sine = protocolPath("sine");
  EXPECT_NEAR(sine.front().x(), 0.0, 1e-12);
  EXPECT_NEAR(sine.back().x(), 2 * M_PI, 1e-9);
  for (std::size_t i = 0; i < sine.size(); ++i) EXPECT_NEAR(sine[i].y(), std::sin(sine[i].x()), 2e-3);
  EXPECT_THROW(protocolPath("zigzag"), InputError);
}

TEST(Protocol, EveryControllerMeetsTheSameSeeds) {
  ProtocolOptions o;
  o.controllers = {"paper", "dipole"};
  o.widths = {1.8, 1.0};
  o.trials = 3;
  const auto specs = expandTrials(o, {"a", "b"});
  ASSERT_EQ(specs.size(), 2u * 2u * 2u * 2u * 3u);
  const std::size_t half = specs.size() / 2;
  std::set<std::uint64_t> seeds;
  for (std::size_t i = 0; i < half; ++i) {
    EXPECT_EQ(specs[i].controller, "paper");
    EXPECT_EQ(specs[i + half].controller, "dipole");
    EXPECT_EQ(specs[i].seed, specs[i + half].seed);
    seeds.insert(specs[i].seed);
  }
  EXPECT_EQ(seeds.size(), half);  // distinct variations within one controller
}

TEST(Protocol, ShardsPartitionTheTrials) {
  ProtocolOptions o;
  o.trials = 5;
  const auto all = expandTrials(o, {"a", "b", "c"});
  std::multiset<std::uint64_t> joined;
  std::size_t total = 0;
  for (int k = 1; k <= 3; ++k) {
    o.shard_index = k;
    o.shard_count = 3;
    const auto part = expandTrials(o, {"a", "b", "c"});
    total += part.size();
    for (const auto& s : part) joined.insert(s.seed);
  }
  EXPECT_EQ(total, all.size());
  std::multiset<std::uint64_t> expected;
  for (const auto& s : all) expected.insert(s.seed);
  EXPECT_EQ(joined, expected);
}

TEST(Protocol, BadOptionsAreInputErrors) {
  ProtocolOptions o;
  o.widths = {1.6, -1.0};
  EXPECT_THROW(expandTrials(o, {"a"}), InputError);
  o.widths = {1.6};
  o.trials = 0;
  EXPECT_THROW(expandTrials(o, {"a"}), InputError);
  int k = 0, n = 0;
  EXPECT_THROW(parseShard("3/2", k, n), InputError);
  EXPECT_THROW(parseShard("x", k, n), InputError);
  parseShard("2/4", k, n);
  EXPECT_EQ(k, 2);
  EXPECT_EQ(n, 4);
}

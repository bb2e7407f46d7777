#include "io/model/node_graph.h"

#include <gtest/gtest.h>

#include "io/model/model_limits.h"
#include "support/input_error_of.h"

namespace papilio::io::detail {
namespace {

using papilio::testing::input_error_of;

NodeGraph chain(std::size_t length) {
  NodeGraph graph;
  for (std::size_t i = 0; i < length; ++i) {
    graph.add("node " + std::to_string(i));
    if (i > 0) graph.link(static_cast<std::uint32_t>(i - 1), static_cast<std::uint32_t>(i));
  }
  return graph;
}

TEST(NodeGraph, AChainAtTheDepthLimitPassesAndOneDeeperIsRefused) {
  EXPECT_EQ(input_error_of([] { check_node_graph(chain(kMaxNodeDepth), "f.glb"); }),
            "no InputError");
  const std::string message =
      input_error_of([] { check_node_graph(chain(kMaxNodeDepth + 1), "f.glb"); });
  EXPECT_NE(message.find("f.glb: nodes nested more than 1000 levels deep"), std::string::npos)
      << message;
  EXPECT_NE(message.find("at most 1000 levels of node nesting"), std::string::npos) << message;
}

TEST(NodeGraph, AMillionDeepChainIsRefusedWithoutOverflowingTheCheck) {
  // The check itself walks with a stack of its own: this would overflow a recursive one.
  const std::string message = input_error_of([] { check_node_graph(chain(1'000'000), "f"); });
  EXPECT_NE(message.find("more than 1000 levels deep"), std::string::npos) << message;
}

TEST(NodeGraph, ACycleNamesANodeOnIt) {
  NodeGraph graph;
  graph.add("node 'a'");
  graph.add("node 'b'");
  graph.add("node 'c'");
  graph.link(0, 1);
  graph.link(1, 2);
  graph.link(2, 1);
  const std::string message = input_error_of([&] { check_node_graph(graph, "f.dae"); });
  EXPECT_NE(message.find("f.dae: node 'b' is its own ancestor (node 'b' -> node 'c' -> node 'b')"),
            std::string::npos)
      << message;
}

TEST(NodeGraph, ALookupStepIsNotNamedInACycleNorCountedInTheDepth) {
  NodeGraph graph;
  const auto a = graph.add("node 'a'");
  const auto key = graph.add("'#a'", false);
  graph.link(a, key);
  graph.link(key, a);
  const std::string message = input_error_of([&] { check_node_graph(graph, "f.dae"); });
  EXPECT_NE(message.find("node 'a' is its own ancestor (node 'a' -> node 'a')"), std::string::npos)
      << message;
  // 1000 nodes with a lookup step between each pair: still 1000 levels.
  NodeGraph steps;
  std::uint32_t last = steps.add("node 0");
  for (std::size_t i = 1; i < kMaxNodeDepth; ++i) {
    const auto step = steps.add("step", false);
    const auto node = steps.add("node " + std::to_string(i));
    steps.link(last, step);
    steps.link(step, node);
    last = node;
  }
  EXPECT_EQ(input_error_of([&] { check_node_graph(steps, "f"); }), "no InputError");
}

TEST(NodeGraph, SharedChildrenCountOncePerParentAsTheyAreCopiedOut) {
  // Node i has node i + 1 as its child twice: 2^40 nodes once copied out, from 41 written.
  NodeGraph graph;
  for (std::uint32_t i = 0; i <= 40; ++i) graph.add("node " + std::to_string(i));
  for (std::uint32_t i = 0; i < 40; ++i) {
    graph.link(i, i + 1);
    graph.link(i, i + 1);
  }
  const std::string message = input_error_of([&] { check_node_graph(graph, "f.gltf"); });
  EXPECT_NE(message.find("more than 100000 nodes once the nodes shared or instanced below"),
            std::string::npos)
      << message;
  // A DAG of the same shape 10 levels deep copies out to 2^11 - 1 nodes: within the limit.
  NodeGraph small;
  for (std::uint32_t i = 0; i <= 10; ++i) small.add("node " + std::to_string(i));
  for (std::uint32_t i = 0; i < 10; ++i) {
    small.link(i, i + 1);
    small.link(i, i + 1);
  }
  EXPECT_EQ(input_error_of([&] { check_node_graph(small, "f.gltf"); }), "no InputError");
}

}  // namespace
}  // namespace papilio::io::detail

#include "io/model/collada_structure.h"

#include <string>

#include <gtest/gtest.h>

#include "support/input_error_of.h"

namespace papilio::io::detail {
namespace {

using papilio::testing::input_error_of;

std::string collada(const std::string& library_nodes, const std::string& scene_nodes) {
  return R"(<?xml version="1.0"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<library_nodes>)" +
         library_nodes +
         R"(</library_nodes>
<library_visual_scenes><visual_scene id="scene">)" +
         scene_nodes + R"(</visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#scene"/></scene></COLLADA>)";
}

std::string check(const std::string& xml) {
  return input_error_of([&] { check_collada_structure(xml, "model file f.dae"); });
}

TEST(ColladaStructure, NodesAndInstancesThatFormTreesPass) {
  EXPECT_EQ(check(collada(R"(<node id="wing" name="wing"/>)",
                          R"(<node id="body"><node id="wing_left"><instance_node url="#wing"/>)"
                          R"(</node><node id="wing_right"><instance_node url="#wing"/></node>)"
                          R"(</node>)")),
            "no InputError");
}

TEST(ColladaStructure, ANodeThatInstancesItselfIsRefused) {
  // Issue 22: this recursed in assimp until the stack was gone (exit 139).
  const std::string message =
      check(collada("", R"(<node id="a" name="a"><instance_node url="#a"/></node>)"));
  EXPECT_NE(message.find("model file f.dae: node 'a' is its own ancestor"), std::string::npos)
      << message;
}

TEST(ColladaStructure, ACycleThroughLibraryNodesAndNamesIsRefused) {
  // a instances b by id; b's child c instances a by its name, as assimp's fallback finds it.
  const std::string message =
      check(collada(R"(<node id="a" name="first"><instance_node url="#b"/></node>)"
                    R"(<node id="b"><node id="c"><instance_node url="#first"/></node></node>)",
                    R"(<node id="root"><instance_node url="#a"/></node>)"));
  EXPECT_NE(message.find("is its own ancestor"), std::string::npos) << message;
  // A node with neither id nor name is found by the url "#" (assimp matches the empty id).
  EXPECT_NE(check(collada(R"(<node><instance_node url="#"/></node>)", "")).find("its own ancestor"),
            std::string::npos);
}

TEST(ColladaStructure, AReferenceWrittenWithCharacterReferencesIsDecodedAsTheParserDoes) {
  const std::string message =
      check(collada("", R"(<node id="A"><instance_node url="#&#65;"/></node>)"));
  EXPECT_NE(message.find("node 'A' is its own ancestor"), std::string::npos) << message;
  EXPECT_NE(check(collada("", R"(<node id="a&amp;b"><instance_node url="#a&amp;b"/></node>)"))
                .find("its own ancestor"),
            std::string::npos);
}

TEST(ColladaStructure, CommentsAndCdataAreNotRead) {
  EXPECT_EQ(check(collada("", R"(<node id="a"><!-- <instance_node url="#a"/> -->)"
                              R"(<extra><![CDATA[<instance_node url="#a"/>]]></extra></node>)")),
            "no InputError");
}

TEST(ColladaStructure, DeeplyNestedNodesAreRefused) {
  // Issue 22: 100,000 nested <node>s overflowed assimp's recursive reader.
  std::string nodes;
  for (int i = 0; i < 100'000; ++i) nodes += "<node>";
  for (int i = 0; i < 100'000; ++i) nodes += "</node>";
  const std::string message = check(collada("", nodes));
  EXPECT_NE(message.find("XML elements nested more than 1000 levels deep; at most 1000"),
            std::string::npos)
      << message;
}

TEST(ColladaStructure, AnInstanceChainDeeperThanTheLimitIsRefused) {
  // Flat in the XML, 2,000 levels deep once instanced.
  std::string library;
  for (int i = 0; i < 2000; ++i)
    library += "<node id=\"n" + std::to_string(i) + "\"><instance_node url=\"#n" +
               std::to_string(i + 1) + "\"/></node>";
  const std::string message = check(collada(library, R"(<node><instance_node url="#n0"/></node>)"));
  EXPECT_NE(message.find("nodes nested more than 1000 levels deep"), std::string::npos) << message;
}

TEST(ColladaStructure, InstancingThatMultipliesPastTheLimitIsRefused) {
  // Each node instances the next twice: 2^30 nodes from 30 written.
  std::string library;
  for (int i = 0; i < 30; ++i) {
    const std::string next = "#n" + std::to_string(i + 1);
    library += "<node id=\"n" + std::to_string(i) + "\"><instance_node url=\"" + next +
               "\"/><instance_node url=\"" + next + "\"/></node>";
  }
  library += R"(<node id="n30"/>)";
  const std::string message = check(collada(library, R"(<node><instance_node url="#n0"/></node>)"));
  EXPECT_NE(message.find("more than 100000 nodes once the nodes shared or instanced"),
            std::string::npos)
      << message;
}

// A <source> of `values` floats read by an accessor of count / stride / params.
std::string with_source(const std::string& array_count, int values, const std::string& accessor) {
  std::string numbers;
  for (int i = 0; i < values; ++i) numbers += "0 ";
  return collada("", "") +
         R"(<library_geometries><geometry id="g"><mesh><source id="p"><float_array id="pa" count=")" +
         array_count + R"(">)" + numbers + R"(</float_array><technique_common>)" + accessor +
         R"(</technique_common></source></mesh></geometry></library_geometries>)";
}

const std::string kXyz =
    R"(<param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>)";

TEST(ColladaStructure, AnAccessorWithinItsArrayPasses) {
  EXPECT_EQ(check(with_source(
                "9", 9, R"(<accessor source="#pa" count="3" stride="3">)" + kXyz + "</accessor>")),
            "no InputError");
}

TEST(ColladaStructure, AnAccessorReadingPastItsArrayIsRefused) {
  // The fuzzer's finding: a float_array whose count did not parse (0) under an accessor
  // of 4 elements; assimp read the values through a null pointer.
  const std::string message = check(with_source(
      "\x95", 0, R"(<accessor source="#pa" count="4" stride="3">)" + kXyz + "</accessor>"));
  EXPECT_NE(message.find("an accessor reads 12 values of array 'pa', which holds 0"),
            std::string::npos)
      << message;
  EXPECT_NE(check(with_source("9", 9,
                              R"(<accessor source="#pa" count="3" stride="3" offset="1">)" + kXyz +
                                  "</accessor>"))
                .find("reads 10 values"),
            std::string::npos);
  EXPECT_NE(check(with_source(
                      "9", 9,
                      R"(<accessor source="#pa" count="0x10" stride="3">)" + kXyz + "</accessor>"))
                .find("reads 48 values"),
            std::string::npos);
  EXPECT_NE(
      check(with_source("9", 9, R"(<accessor source="#pa" count="-1">)" + kXyz + "</accessor>"))
          .find("has count -1"),
      std::string::npos);
}

}  // namespace
}  // namespace papilio::io::detail

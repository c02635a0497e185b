// URDF files that are no robot, refused before they reach the parsers or
// the dynamics: too deep or too long for urdfdom's and kdl_parser's
// recursion, elements urdfdom logs an error for and still returns, names
// that are not UTF-8, joint cycles, and values no joint or link has.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "elbench/model/parameter_error.hpp"
#include "elbench/model/urdf_chain.hpp"
#include "elbench/model/xml_shape.hpp"

using namespace elbench;

namespace {

std::string spatial_3dof() {
  std::ifstream in(std::string(ELBENCH_SOURCE_DIR) + "/test/data/urdf/spatial_3dof.urdf", std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

/// The ParameterError of reading `text` (written to a file) to the tool.
ParameterError refusal(const std::string& text) {
  // One file per test process: ctest runs the cases in parallel.
  const auto name = "elbench_bounds_" + std::to_string(::getpid()) + ".urdf";
  const auto file = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(file, std::ios::binary) << text;
  try {
    model::read_urdf_chain({file, "", "tool"});
  } catch (const ParameterError& e) {
    return e;
  }
  FAIL("accepted");
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("an XML text's depth and root children are found past comments, CDATA and quoted '>'", "[model][urdf]") {
  const model::XmlShape shape = model::xml_shape(
      "<?xml version=\"1.0\"?><!-- <joint> --><robot name=\"a>b\"><link name='x/>'/><joint><origin/></joint>"
      "<![CDATA[<joint>]]><joint/></robot>");
  CHECK(shape.depth == 3);  // robot, joint, origin
  CHECK(shape.root_children.at("joint") == 2);
  CHECK(shape.root_children.at("link") == 1);
}

TEST_CASE("a URDF too deep or too long for the parsers' recursion is refused before they see it", "[model][urdf]") {
  // 100 000 nested elements overflowed TinyXML's stack (SIGSEGV).
  std::string deep = "<robot name=\"deep\">";
  for (int i = 0; i < 100000; ++i) deep += "<a>";
  const ParameterError nested = refusal(deep);
  CHECK(nested.key() == "file");
  CHECK_THAT(nested.what(), Catch::Matchers::Contains("nests elements 100001 deep"));
  // A 10 000-joint chain overflowed kdl_parser's recursion; 5 000 ran for ever.
  std::string chain = "<robot name=\"long\"><link name=\"l0\"/>";
  for (int i = 1; i <= 10000; ++i) {
    const std::string a = std::to_string(i - 1), b = std::to_string(i);
    chain += "<joint name=\"j" + b + "\" type=\"fixed\"><parent link=\"l" + a + "\"/><child link=\"l" + b +
             "\"/></joint><link name=\"l" + b + "\"/>";
  }
  const ParameterError joints = refusal(chain + "</robot>");
  CHECK_THAT(joints.what(), Catch::Matchers::Contains("has 10001 <link> elements"));
}

TEST_CASE("urdfdom's errors refuse a file even when it returns a model", "[model][urdf]") {
  // urdfdom logs "Could not parse inertial element" and still returns the
  // model: the link's mass would be whatever it had read so far.
  const ParameterError e = refusal(replaced(spatial_3dof(), "<mass value=\"0.8\"/>", "<mass value=\"0.8kg\"/>"));
  CHECK(e.key() == "file");
  CHECK_THAT(e.what(), Catch::Matchers::Contains("urdfdom says: Inertial: mass [0.8kg] is not a float"));
}

TEST_CASE("URDF names, joints and links no robot has are refused at file", "[model][urdf]") {
  const std::string text = spatial_3dof();
  struct Case {
    std::string text;
    const char* says;
  };
  for (const Case& c : {
           Case{replaced(text, "name=\"pitch\"", "name=\"pi\xe9tch\""), "line 20: a byte that is not UTF-8"},
           Case{replaced(text, "lower=\"-2\" upper=\"2\"", "lower=\"2\" upper=\"-2\""),
                "joint 'pitch': its lower limit 2 is above its upper limit -2"},
           Case{replaced(text, "damping=\"0.1\"", "damping=\"-0.1\""), "joint 'pitch': its damping -0.1 is not >= 0"},
           Case{replaced(text, "<mass value=\"0.8\"/>", "<mass value=\"1e5\"/>"),
                "link 'link3': mass 100000 kg is neither 0 (a frame) nor within [1e-06, 10000] kg"},
           Case{replaced(text, "</robot>",
                         "<joint name=\"c1\" type=\"fixed\"><parent link=\"ca\"/><child link=\"cb\"/></joint>"
                         "<joint name=\"c2\" type=\"fixed\"><parent link=\"cb\"/><child link=\"ca\"/></joint>"
                         "<link name=\"ca\"/><link name=\"cb\"/></robot>"),
                "link 'ca' is not below the root link 'base': its joints form a cycle"},
       }) {
    INFO(c.says);
    const ParameterError e = refusal(c.text);
    CHECK(e.key() == "file");
    CHECK_THAT(e.what(), Catch::Matchers::Contains(c.says));
  }
}

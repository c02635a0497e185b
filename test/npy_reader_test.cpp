// The .npy reader against files NumPy wrote (test/data/npy, np.save of a
// structured array: an independent writer), against elbench's own writer's
// header, and against the damaged and foreign files it must refuse.
#include <catch2/catch.hpp>
#include <cstring>
#include <fstream>
#include <sstream>

#include "elbench/metrics/npy_reader.hpp"
#include "elbench/metrics/npy_trace.hpp"

using namespace elbench;

namespace {

std::string bytes_of(const std::string& name) {
  std::ifstream in(std::string(ELBENCH_SOURCE_DIR) + "/test/data/npy/" + name, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string doubles(std::initializer_list<double> values) {
  std::string out;
  for (const double v : values) out.append(reinterpret_cast<const char*>(&v), sizeof v);
  return out;
}

}  // namespace

TEST_CASE("a .npy NumPy wrote is read exactly", "[npy]") {
  // np.save of t = [0, 0.5, 1], e1 = [1.5, -2.25, 1e-300], khat0 = [3, 4, 5].
  const auto npy = metrics::read_npy_trace(bytes_of("numpy_written.npy"), "numpy_written.npy");
  REQUIRE(npy.names == std::vector<std::string>{"t", "e1", "khat0"});
  CHECK(npy.columns[0] == std::vector<double>{0, 0.5, 1.0});
  CHECK(npy.columns[1] == std::vector<double>{1.5, -2.25, 1e-300});
  CHECK(npy.columns[2] == std::vector<double>{3, 4, 5});
}

TEST_CASE("elbench's own header reads back with its rows", "[npy]") {
  const std::string file = metrics::NpyTrace::header({"t", "e1"}, 2) + doubles({0.0, 1.0, 0.25, -1.0});
  const auto npy = metrics::read_npy_trace(file, "own.npy");
  CHECK(npy.names == std::vector<std::string>{"t", "e1"});
  CHECK(npy.columns[0] == std::vector<double>{0.0, 0.25});
  CHECK(npy.columns[1] == std::vector<double>{1.0, -1.0});
  // No rows: a run that never started.
  CHECK(metrics::read_npy_trace(metrics::NpyTrace::header({"t"}, 0), "empty.npy").columns[0].empty());
}

TEST_CASE("damaged and foreign .npy files are refused, named", "[npy]") {
  const std::string good = metrics::NpyTrace::header({"t", "e1"}, 2) + doubles({0.0, 1.0, 0.25, -1.0});
  const auto refused = [](const std::string& bytes, const char* why) {
    CHECK_THROWS_WITH(metrics::read_npy_trace(bytes, "x.npy"),
                      Catch::StartsWith("x.npy: not an elbench .npy trace") && Catch::Contains(why));
  };
  refused(good.substr(0, good.size() - 8), "its data are 24 bytes, its header says 2 rows of 2 float64");
  refused(good + "junk", "its data are");
  refused("not numpy at all", "no .npy magic");
  refused(good.substr(0, 20), "a header longer than the file");
  std::string v3 = good;
  v3[6] = 3;
  refused(v3, "format version 3.0");
  std::string v11 = good;
  v11[7] = 1;
  refused(v11, "format version 1.1");
  std::string v2 = good.substr(0, 11);
  v2[6] = 2;
  refused(v2, "a truncated header");
  refused(bytes_of("float32.npy"), "field 't' is not little-endian float64");
  refused(bytes_of("plain_2d.npy"), "expected '['");
  std::string fortran = good;
  const auto at = fortran.find("False");
  fortran.replace(at, 5, "True ");
  refused(fortran, "Fortran order");
  std::string two_d = good;
  two_d.replace(two_d.find("(                   2,)"), 23, "(2, 1)                 ");
  refused(two_d, "a 1-d shape");
}

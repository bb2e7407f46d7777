#include "io/model/ply_structure.h"

#include <string>

#include <gtest/gtest.h>

#include "support/input_error_of.h"

namespace papilio::io::detail {
namespace {

using papilio::testing::input_error_of;

std::string check(const std::string& bytes) {
  return input_error_of([&] { check_ply_structure(bytes, "model file f.ply"); });
}

TEST(PlyStructure, AHeaderWithoutEndHeaderIsRefused) {
  // Issue 22: these 38 bytes spun assimp forever, deaf to SIGTERM.
  const std::string message = check("ply\nformat ascii 1.0\nelement vertex 1\n");
  EXPECT_EQ(message,
            "model file f.ply: its PLY header has no end_header line within the first 65536 "
            "bytes; a PLY header ends with a line \"end_header\" (LF line ends)");
}

TEST(PlyStructure, EndHeaderPastTheLimitIsRefused) {
  std::string header = "ply\nformat ascii 1.0\n";
  while (header.size() < 70'000) header += "comment padding padding padding padding\n";
  EXPECT_NE(check(header + "end_header\n").find("no end_header line"), std::string::npos);
}

TEST(PlyStructure, AHeaderEndingAsAssimpReadsLinesPasses) {
  EXPECT_EQ(check("ply\nformat ascii 1.0\nelement vertex 0\nend_header\n"), "no InputError");
  EXPECT_EQ(check("PLY\r\nformat ascii 1.0\r\n  end_header  \r\n"), "no InputError");
  EXPECT_EQ(check("ply\nformat ascii 1.0\nend_header"), "no InputError");  // the file's end
}

TEST(PlyStructure, AnEndHeaderAssimpWouldSkipDoesNotCount) {
  // assimp ends a line's content at CR, FF or NUL and skips the rest of it up to LF: the
  // fuzzer's hang hid end_header behind NULs; CR-only line ends hide every line.
  EXPECT_NE(check(std::string("ply\nformat ascii 1.0\n\x05\0\0end_header\n", 30))
                .find("no end_header line"),
            std::string::npos);
  EXPECT_NE(check("ply\rformat ascii 1.0\rend_header\r").find("no end_header line"),
            std::string::npos);
}

TEST(PlyStructure, AsciiDataWithALineEndAssimpCannotFinishIsRefused) {
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 1\nend_header\n";
  EXPECT_NE(check(header + "0 0 0\r").find("has a CR, FF or NUL after its last line feed"),
            std::string::npos);
  EXPECT_EQ(check(header + "0 0 0\r\n"), "no InputError");
  EXPECT_EQ(check(header + "0 0 0"), "no InputError");
  // Binary data may hold any byte.
  EXPECT_EQ(check("ply\nformat binary_little_endian 1.0\nelement vertex 1\nend_header\n" +
                  std::string("\0\r\0\0", 4)),
            "no InputError");
}

TEST(PlyStructure, ASecondVertexOrFaceElementIsRefused) {
  // The fuzzer's finding (assimp issue 5738): assimp sized the vertices by the first vertex
  // element and wrote the second's past them, corrupting the heap.
  const std::string message = check(
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nelement vertex 2\n"
      "property float x\nend_header\n0\n0\n0\n");
  EXPECT_NE(message.find("declares a second vertex element"), std::string::npos) << message;
  EXPECT_NE(check("ply\nformat ascii 1.0\nelement vertex 1\nelement face 1\nelement tristrips 1\n"
                  "end_header\n0\n0\n0\n")
                .find("declares a second face element"),
            std::string::npos);
}

TEST(PlyStructure, MoreInstancesThanBytesAreRefused) {
  // assimp loops over and allocates for the declared count, whatever follows.
  const std::string message = check(
      "ply\nformat ascii 1.0\nelement vertex 3\nelement thing 4000000000\nend_header\n"
      "0 0 0\n");
  EXPECT_NE(message.find("declares 4000000003 element instances but 6 bytes follow it"),
            std::string::npos)
      << message;
  // An element name assimp does not know is where it reads the count from.
  EXPECT_NE(check("ply\nformat ascii 1.0\nelement 999999 x\nend_header\n0\n")
                .find("declares 999999 element instances"),
            std::string::npos);
  EXPECT_EQ(check("ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nend_header\n0\n1\n"),
            "no InputError");
}

TEST(PlyStructure, NotAPlyIsRefused) {
  EXPECT_NE(check("solid x\n").find("is not a PLY"), std::string::npos);
  EXPECT_NE(check("").find("is not a PLY"), std::string::npos);
}

}  // namespace
}  // namespace papilio::io::detail

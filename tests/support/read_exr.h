#pragma once
// Tests' reader of papilio's EXR files through OpenEXR's own API: every
// channel as floats (rows top to bottom), its stored type, and the header's
// string, float and matrix attributes. Link PkgConfig::OPENEXR.

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <ImfChannelList.h>
#include <ImfFloatAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfMatrixAttribute.h>
#include <ImfStringAttribute.h>

namespace papilio::testing {

struct ExrContents {
  int width = 0, height = 0;
  std::string compression;
  std::map<std::string, std::vector<float>> channels;
  std::map<std::string, bool> full_float;  // FLOAT (32 bit) or HALF
  std::map<std::string, std::string> strings;
  std::map<std::string, float> floats;
  std::map<std::string, Imath::M44f> matrices;

  float at(const std::string& channel, int x, int y) const {
    return channels.at(channel)[static_cast<std::size_t>(y) * width + x];
  }
};

inline ExrContents read_exr(const std::filesystem::path& file) {
  Imf::InputFile in(file.c_str());
  const Imf::Header& h = in.header();
  const Imath::Box2i dw = h.dataWindow();
  ExrContents c;
  c.width = dw.max.x - dw.min.x + 1;
  c.height = dw.max.y - dw.min.y + 1;
  c.compression = h.compression() == Imf::ZIP_COMPRESSION    ? "zip"
                  : h.compression() == Imf::DWAA_COMPRESSION ? "dwaa"
                                                             : "other";
  Imf::FrameBuffer buffer;
  const std::size_t pixels = static_cast<std::size_t>(c.width) * c.height;
  for (auto it = h.channels().begin(); it != h.channels().end(); ++it) {
    std::vector<float>& values = c.channels[it.name()];
    values.resize(pixels);
    c.full_float[it.name()] = it.channel().type == Imf::FLOAT;
    // Reading converts HALF to the FLOAT slice.
    buffer.insert(it.name(), Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(values.data()),
                                        sizeof(float), sizeof(float) * c.width));
  }
  in.setFrameBuffer(buffer);
  in.readPixels(dw.min.y, dw.max.y);
  for (auto it = h.begin(); it != h.end(); ++it) {
    if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
      c.strings[it.name()] = s->value();
    if (const auto* f = dynamic_cast<const Imf::FloatAttribute*>(&it.attribute()))
      c.floats[it.name()] = f->value();
    if (const auto* m = dynamic_cast<const Imf::M44fAttribute*>(&it.attribute()))
      c.matrices[it.name()] = m->value();
  }
  return c;
}

}  // namespace papilio::testing

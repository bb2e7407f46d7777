#include "io/exr/exr_encoder.h"

#include <cstring>
#include <stdexcept>

#include <Imath/half.h>
#include <ImfChannelList.h>
#include <ImfCompression.h>
#include <ImfFloatAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfMatrixAttribute.h>
#include <ImfOutputFile.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>

namespace papilio::io {
namespace {

// OpenEXR writes through an OStream; this one grows a byte vector, so the
// file reaches disk in one atomic write like every other frame.
class MemoryStream : public Imf::OStream {
 public:
  MemoryStream() : Imf::OStream("memory") {}
  void write(const char c[], int n) override {
    const std::size_t end = position_ + static_cast<std::size_t>(n);
    if (end > bytes_.size()) bytes_.resize(end);
    std::memcpy(bytes_.data() + position_, c, static_cast<std::size_t>(n));
    position_ = end;
  }
  uint64_t tellp() override { return position_; }
  void seekp(uint64_t pos) override { position_ = static_cast<std::size_t>(pos); }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
  std::size_t position_ = 0;
};

Imath::M44f to_imath(const glm::mat4& m) {
  // Imath multiplies row vectors (p' = p M), glm column vectors (p' = M p):
  // Imath's M[r][c] is the column-vector matrix's (c, r), which glm stores
  // as m[r][c] (column first).
  Imath::M44f out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out[r][c] = m[r][c];
  return out;
}

Imf::Compression to_imf(ExrCompression compression) {
  switch (compression) {
    case ExrCompression::dwaa:
      return Imf::DWAA_COMPRESSION;
    case ExrCompression::piz:
      return Imf::PIZ_COMPRESSION;
    case ExrCompression::rle:
      return Imf::RLE_COMPRESSION;
    case ExrCompression::zips:
      return Imf::ZIPS_COMPRESSION;
    case ExrCompression::none:
      return Imf::NO_COMPRESSION;
    case ExrCompression::zip:
      break;
  }
  return Imf::ZIP_COMPRESSION;
}

}  // namespace

const char* exr_compression_name(ExrCompression compression) {
  switch (compression) {
    case ExrCompression::dwaa:
      return "dwaa";
    case ExrCompression::piz:
      return "piz";
    case ExrCompression::rle:
      return "rle";
    case ExrCompression::zips:
      return "zips";
    case ExrCompression::none:
      return "none";
    case ExrCompression::zip:
      break;
  }
  return "zip";
}

std::vector<std::uint8_t> encode_exr(const ExrFrame& frame, ExrCompression compression) {
  try {
    Imf::Header header(frame.width, frame.height);
    header.compression() = to_imf(compression);
    // zlib's fastest level (ZIP and ZIPS): the frames are smooth, and the
    // encode pool keeps pace with the renderer only if compression is cheap
    // (docs/outputs.md).
    header.zipCompressionLevel() = 1;
    Imf::FrameBuffer buffer;
    // A file's channel and its slice must share a type: half channels get
    // their own packed copy, float ones are read in place.
    const std::size_t pixels = static_cast<std::size_t>(frame.width) * frame.height;
    std::vector<std::vector<Imath::half>> halves;
    halves.reserve(frame.channels.size());
    for (const ExrChannel& c : frame.channels) {
      header.channels().insert(c.name, Imf::Channel(c.full_float ? Imf::FLOAT : Imf::HALF));
      if (c.full_float) {
        buffer.insert(
            c.name,
            Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(c.first)),
                       sizeof(float) * c.pixel_stride,
                       sizeof(float) * c.pixel_stride * static_cast<std::size_t>(frame.width)));
        continue;
      }
      std::vector<Imath::half>& h = halves.emplace_back(pixels);
      for (std::size_t i = 0; i < pixels; ++i) h[i] = Imath::half(c.first[i * c.pixel_stride]);
      buffer.insert(c.name,
                    Imf::Slice(Imf::HALF, reinterpret_cast<char*>(h.data()), sizeof(Imath::half),
                               sizeof(Imath::half) * static_cast<std::size_t>(frame.width)));
    }
    for (const auto& [name, value] : frame.strings)
      header.insert(name, Imf::StringAttribute(value));
    for (const auto& [name, value] : frame.floats) header.insert(name, Imf::FloatAttribute(value));
    if (frame.world_to_camera) Imf::addWorldToCamera(header, to_imath(*frame.world_to_camera));
    if (frame.world_to_ndc) Imf::addWorldToNDC(header, to_imath(*frame.world_to_ndc));
    MemoryStream stream;
    {
      // One thread: the frames themselves are encoded in parallel by the pool.
      Imf::OutputFile file(stream, header, 1);
      file.setFrameBuffer(buffer);
      file.writePixels(frame.height);
    }  // the file's destructor writes the line offset table
    return stream.take();
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("OpenEXR: ") + e.what());
  }
}

}  // namespace papilio::io

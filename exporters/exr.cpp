#include "exporters/exr.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfFramesPerSecond.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStandardAttributes.h>
#include <ImfStdIO.h>
#include <ImfStringAttribute.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/error.h"

namespace reactgan {

namespace {

struct Channel {
  const char* name;
  const float* values;  // width * height, rows top to bottom, `stride` floats apart
  int stride;
};

// Encodes in memory so that the file appears only once complete (write_file_atomically).
std::string encode_exr(int width, int height, const std::vector<Channel>& channels,
                       Imf::Header header) {
  header.compression() = Imf::ZIP_COMPRESSION;  // lossless; ~2-3x smaller on smooth motion
  for (const Channel& channel : channels) header.channels().insert(channel.name, Imf::FLOAT);
  Imf::FrameBuffer frame_buffer;
  for (const Channel& channel : channels)
    frame_buffer.insert(
        channel.name,
        Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(channel.values)),
                   sizeof(float) * channel.stride, sizeof(float) * channel.stride * width));
  Imf::StdOSStream stream;
  {
    Imf::OutputFile file(stream, header);  // completes the file (offset table) when destroyed
    file.setFrameBuffer(frame_buffer);
    file.writePixels(height);
  }
  return stream.str();
}

}  // namespace

void write_joint_texture_exr(const std::string& path, const Motion& motion,
                             const std::vector<std::string>& joint_names) {
  if (motion.empty() || motion.joints == 0)
    throw InputError(path + ": cannot write an empty motion as an EXR joint texture");
  if (static_cast<int>(joint_names.size()) != motion.joints)
    throw std::invalid_argument("write_joint_texture_exr: one name per joint expected");
  Imf::Header header(motion.joints, motion.frames);
  std::string names;
  for (const std::string& name : joint_names) names += (names.empty() ? "" : ",") + name;
  header.insert("reactgan:joints", Imf::StringAttribute(names));
  header.insert("reactgan:units", Imf::StringAttribute("metres, +Y up; R G B = x y z"));
  // Rational fps: exact for integer rates, 1/1000 resolution otherwise.
  const int milli_fps = static_cast<int>(std::lround(motion.fps * 1000.0));
  Imf::addFramesPerSecond(header, milli_fps % 1000 == 0 ? Imf::Rational(milli_fps / 1000, 1)
                                                        : Imf::Rational(milli_fps, 1000));
  const float* xyz = motion.positions.data();
  write_file_atomically(path,
                        encode_exr(motion.joints, motion.frames,
                                   {{"R", xyz, 3}, {"G", xyz + 1, 3}, {"B", xyz + 2, 3}}, header));
}

void write_attention_exr(const std::string& path, const std::vector<float>& weights, int frames) {
  if (frames <= 0 || weights.size() != static_cast<size_t>(frames) * frames)
    throw std::invalid_argument("attention map: expected frames x frames weights");
  Imf::Header header(frames, frames);
  header.insert("reactgan:axes", Imf::StringAttribute("x = A's frame, y = B's frame"));
  write_file_atomically(path, encode_exr(frames, frames, {{"Y", weights.data(), 1}}, header));
}

ExrImage read_exr(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such file");
  try {
    Imf::InputFile file(path.c_str());
    const Imf::Header& header = file.header();
    const Imath::Box2i window = header.dataWindow();
    ExrImage image;
    image.width = window.max.x - window.min.x + 1;
    image.height = window.max.y - window.min.y + 1;
    Imf::FrameBuffer frame_buffer;
    const size_t pixels = static_cast<size_t>(image.width) * image.height;
    for (auto channel = header.channels().begin(); channel != header.channels().end(); ++channel) {
      std::vector<float>& values = image.channels[channel.name()];
      values.assign(pixels, 0.0f);
      // The slice's origin is pixel (0, 0), which may lie outside the data window.
      char* origin =
          reinterpret_cast<char*>(values.data()) -
          sizeof(float) * (window.min.x + static_cast<ptrdiff_t>(window.min.y) * image.width);
      frame_buffer.insert(channel.name(), Imf::Slice(Imf::FLOAT, origin, sizeof(float),
                                                     sizeof(float) * image.width));
    }
    file.setFrameBuffer(frame_buffer);
    file.readPixels(window.min.y, window.max.y);
    for (auto attribute = header.begin(); attribute != header.end(); ++attribute)
      if (const auto* text = dynamic_cast<const Imf::StringAttribute*>(&attribute.attribute()))
        image.string_attributes[attribute.name()] = text->value();
    if (Imf::hasFramesPerSecond(header)) {
      const Imf::Rational fps = Imf::framesPerSecond(header);
      image.frames_per_second = static_cast<double>(fps);
    }
    return image;
  } catch (const std::exception& error) {
    throw InputError(path + ": not a readable OpenEXR file (" + error.what() + ")");
  }
}

Motion motion_from_joint_texture(const ExrImage& image, const std::string& path) {
  for (const char* name : {"R", "G", "B"})
    if (!image.channels.count(name))
      throw InputError(path + ": not a joint texture (no " + name + " channel)");
  Motion motion(image.height, image.width,
                image.frames_per_second > 0 ? static_cast<float>(image.frames_per_second) : 15.0f);
  const auto& r = image.channels.at("R");
  const auto& g = image.channels.at("G");
  const auto& b = image.channels.at("B");
  for (size_t i = 0; i < r.size(); ++i) {
    motion.positions[3 * i] = r[i];
    motion.positions[3 * i + 1] = g[i];
    motion.positions[3 * i + 2] = b[i];
  }
  return motion;
}

}  // namespace reactgan

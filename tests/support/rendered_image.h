// Renders an SVG with a real renderer (rsvg-convert, librsvg2-bin) and reads
// the pixels back without an image library: gdk-pixbuf-csource --raw
// (libgdk-pixbuf2.0-bin) dumps a PNG's pixels as a C string literal.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/run_command.h"

namespace pocsynth::testing {

struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;  ///< 3 (RGB) or 4 (RGBA)
  int rowstride = 0;
  std::vector<std::uint8_t> data;
  const std::uint8_t* At(int x, int y) const { return &data[y * rowstride + x * channels]; }
};

/// Runs a shell command; its exit status.
inline int Shell(const std::string& command) {
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

/// Decodes the C string literals of gdk-pixbuf-csource's output.
inline std::vector<std::uint8_t> CStringBytes(const std::string& source) {
  std::vector<std::uint8_t> bytes;
  std::size_t i = source.find("{ \"\"");
  if (i == std::string::npos) return bytes;
  bool in_string = false;
  for (i += 2; i < source.size(); ++i) {
    const char c = source[i];
    if (!in_string) {
      if (c == '"') in_string = true;
      if (c == '/' && i + 1 < source.size() && source[i + 1] == '*') {
        i = source.find("*/", i);
        if (i == std::string::npos) break;
        ++i;
      }
      if (c == '}') break;
      continue;
    }
    if (c == '"') {
      in_string = false;
    } else if (c == '\\') {
      const char e = source[++i];
      if (e >= '0' && e <= '7') {
        int value = 0, digits = 0;
        while (digits < 3 && source[i] >= '0' && source[i] <= '7') {
          value = value * 8 + (source[i++] - '0');
          ++digits;
        }
        --i;
        bytes.push_back(static_cast<std::uint8_t>(value));
      } else {
        const char* kEscapes = "n\nt\tr\r\\\\\"\"??";
        char out = e;
        for (const char* p = kEscapes; *p; p += 2) {
          if (*p == e) out = p[1];
        }
        bytes.push_back(static_cast<std::uint8_t>(out));
      }
    } else {
      bytes.push_back(static_cast<std::uint8_t>(c));
    }
  }
  return bytes;
}

inline std::uint32_t BigEndian(const std::vector<std::uint8_t>& b, std::size_t at) {
  return (std::uint32_t{b[at]} << 24) | (std::uint32_t{b[at + 1]} << 16) |
         (std::uint32_t{b[at + 2]} << 8) | b[at + 3];
}

/// Reads a PNG's pixels; nullopt (with `error` set) when the tool fails.
inline std::optional<Image> ReadPng(const std::string& png_path, std::string* error) {
  const std::string dump = png_path + ".c";
  if (Shell("gdk-pixbuf-csource --raw --name=image " + ShellQuote(png_path) + " > " +
            ShellQuote(dump) + " 2>/dev/null") != 0) {
    *error = "gdk-pixbuf-csource failed on " + png_path;
    return std::nullopt;
  }
  std::ifstream in(dump);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(dump.c_str());
  const std::vector<std::uint8_t> bytes = CStringBytes(text.str());
  if (bytes.size() < 24 || std::string(bytes.begin(), bytes.begin() + 4) != "GdkP") {
    *error = "no pixel dump for " + png_path;
    return std::nullopt;
  }
  Image image;
  const std::uint32_t type = BigEndian(bytes, 8);
  image.channels = (type & 0xff) == 2 ? 4 : 3;
  image.rowstride = static_cast<int>(BigEndian(bytes, 12));
  image.width = static_cast<int>(BigEndian(bytes, 16));
  image.height = static_cast<int>(BigEndian(bytes, 20));
  image.data.assign(bytes.begin() + 24, bytes.end());
  if (image.height < 1 ||
      image.data.size() < static_cast<std::size_t>(image.rowstride) * (image.height - 1) +
                              static_cast<std::size_t>(image.width) * image.channels) {
    *error = "short pixel dump for " + png_path;
    return std::nullopt;
  }
  return image;
}

/// Renders `svg_path` to `png_path` at `width` pixels with rsvg-convert and
/// reads it back; nullopt (with `error` set) when a tool fails.
inline std::optional<Image> RenderSvg(const std::string& svg_path, const std::string& png_path,
                                      int width, std::string* error) {
  if (Shell("rsvg-convert -w " + std::to_string(width) + " " + ShellQuote(svg_path) + " -o " +
            ShellQuote(png_path) + " 2>/dev/null") != 0) {
    *error = "rsvg-convert failed on " + svg_path;
    return std::nullopt;
  }
  return ReadPng(png_path, error);
}

struct Rgb {
  int r = 0, g = 0, b = 0;
};

/// "#RRGGBB".
inline Rgb ParseColour(const std::string& hex) {
  return {std::stoi(hex.substr(1, 2), nullptr, 16), std::stoi(hex.substr(3, 2), nullptr, 16),
          std::stoi(hex.substr(5, 2), nullptr, 16)};
}

/// Whether the pixel is within `tolerance` per channel of `colour`.
inline bool Near(const std::uint8_t* p, const Rgb& colour, int tolerance) {
  return std::abs(p[0] - colour.r) <= tolerance && std::abs(p[1] - colour.g) <= tolerance &&
         std::abs(p[2] - colour.b) <= tolerance;
}

/// Pixels in rows [y0, y1) within `tolerance` per channel of the colour
/// "#RRGGBB".
inline int CountColour(const Image& image, const std::string& hex, int tolerance, int y0, int y1) {
  const Rgb colour = ParseColour(hex);
  int count = 0;
  for (int y = y0; y < y1 && y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) count += Near(image.At(x, y), colour, tolerance);
  }
  return count;
}

}  // namespace pocsynth::testing

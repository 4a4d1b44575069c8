// SPDX-License-Identifier: MIT
#pragma once
// An independent reader for the VTK XML files writer.vtk produces, written from
// the format description (VTK User's Guide, ch. 19) rather than from the writer:
// a small XML parser for the markup, and a decoder for inline ascii arrays and
// for the appended raw section (per array: byte count as header_type, then the
// values; `offset` counts from the byte after '_').
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace writer_test {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;
  std::vector<XmlElement> children;

  const std::string& attr(const std::string& key) const {
    const auto it = attributes.find(key);
    if (it == attributes.end()) throw std::runtime_error("<" + name + "> has no attribute " + key);
    return it->second;
  }
  const XmlElement& child(const std::string& child_name) const {
    for (const XmlElement& c : children) {
      if (c.name == child_name) return c;
    }
    throw std::runtime_error("<" + name + "> has no child <" + child_name + ">");
  }
  std::vector<const XmlElement*> children_named(const std::string& child_name) const {
    std::vector<const XmlElement*> out;
    for (const XmlElement& c : children) {
      if (c.name == child_name) out.push_back(&c);
    }
    return out;
  }
};

struct VtkDocument {
  XmlElement root;
  std::string bytes;               // the whole file
  std::size_t raw_begin = std::string::npos;  // first byte after '_', if appended
};

class XmlParser {
 public:
  explicit XmlParser(const std::string& text) : s_(text) {}

  VtkDocument parse() {
    VtkDocument doc;
    doc.bytes = s_;
    skip_space();
    if (s_.compare(p_, 5, "<?xml") == 0) p_ = s_.find("?>", p_) + 2;
    skip_space();
    doc.root = element(doc);
    return doc;
  }

 private:
  XmlElement element(VtkDocument& doc) {
    expect('<');
    XmlElement e;
    e.name = name();
    for (;;) {
      skip_space();
      if (s_.compare(p_, 2, "/>") == 0) {
        p_ += 2;
        return e;
      }
      if (s_[p_] == '>') {
        ++p_;
        break;
      }
      const std::string key = name();
      skip_space();
      expect('=');
      skip_space();
      expect('"');
      const std::size_t end = s_.find('"', p_);
      e.attributes[key] = unescape(s_.substr(p_, end - p_));
      p_ = end + 1;
    }
    if (e.name == "AppendedData") {
      // Raw bytes follow the '_': markup parsing stops here.
      const std::size_t underscore = s_.find('_', p_);
      doc.raw_begin = underscore + 1;
      p_ = s_.size();
      return e;
    }
    for (;;) {
      const std::size_t lt = s_.find('<', p_);
      if (lt == std::string::npos) throw std::runtime_error("unterminated <" + e.name + ">");
      e.text += s_.substr(p_, lt - p_);
      p_ = lt;
      if (s_.compare(p_, 2, "</") == 0) {
        p_ += 2;
        const std::string closing = name();
        if (closing != e.name) throw std::runtime_error("</" + closing + "> closes <" + e.name + ">");
        skip_space();
        expect('>');
        return e;
      }
      e.children.push_back(element(doc));
      if (p_ >= s_.size()) return e;  // the appended section ended the markup
    }
  }

  std::string name() {
    const std::size_t begin = p_;
    while (p_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[p_])) || s_[p_] == '_' || s_[p_] == ':')) ++p_;
    if (p_ == begin) throw std::runtime_error("expected a name at byte " + std::to_string(begin));
    return s_.substr(begin, p_ - begin);
  }
  void expect(char c) {
    if (p_ >= s_.size() || s_[p_] != c) {
      throw std::runtime_error(std::string("expected '") + c + "' at byte " + std::to_string(p_));
    }
    ++p_;
  }
  void skip_space() {
    while (p_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[p_]))) ++p_;
  }
  static std::string unescape(std::string v) {
    const std::pair<const char*, const char*> entities[] = {
        {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}};
    for (const auto& [from, to] : entities) {
      for (std::size_t k = v.find(from); k != std::string::npos; k = v.find(from, k + 1)) {
        v.replace(k, std::strlen(from), to);
      }
    }
    return v;
  }

  const std::string& s_;
  std::size_t p_ = 0;
};

inline VtkDocument parse_vtk(const std::string& text) { return XmlParser(text).parse(); }

// Size in bytes of one appended block header.
inline std::size_t header_size(const VtkDocument& doc) {
  const std::string& type = doc.root.attr("header_type");
  if (type == "UInt64") return 8;
  if (type == "UInt32") return 4;
  throw std::runtime_error("unknown header_type " + type);
}

inline std::uint64_t read_header(const VtkDocument& doc, std::size_t at) {
  std::uint64_t bytes = 0;
  const std::size_t size = header_size(doc);
  if (at + size > doc.bytes.size()) throw std::runtime_error("appended block header past the end of the file");
  std::memcpy(&bytes, doc.bytes.data() + at, size);  // little-endian host, as the file says
  return bytes;
}

// The values of a DataArray; T must match its declared type (checked).
template <class T>
std::vector<T> array_values(const VtkDocument& doc, const XmlElement& array, const char* vtk_type) {
  if (array.attr("type") != vtk_type) {
    throw std::runtime_error("array " + array.attr("Name") + " has type " + array.attr("type") + ", expected " + vtk_type);
  }
  std::vector<T> out;
  const std::string& format = array.attr("format");
  if (format == "ascii") {
    std::istringstream in(array.text);
    std::string token;
    while (in >> token) {
      char* end = nullptr;
      if constexpr (std::is_floating_point_v<T>) {
        out.push_back(std::strtod(token.c_str(), &end));
      } else if constexpr (std::is_signed_v<T>) {
        out.push_back(static_cast<T>(std::strtoll(token.c_str(), &end, 10)));
      } else {
        out.push_back(static_cast<T>(std::strtoull(token.c_str(), &end, 10)));
      }
      if (*end != '\0') throw std::runtime_error("bad number '" + token + "' in array " + array.attr("Name"));
    }
    return out;
  }
  if (format != "appended") throw std::runtime_error("unsupported format " + format);
  if (doc.raw_begin == std::string::npos) throw std::runtime_error("appended array but no AppendedData");
  const std::size_t at = doc.raw_begin + std::stoull(array.attr("offset"));
  const std::uint64_t bytes = read_header(doc, at);
  if (bytes % sizeof(T) != 0) throw std::runtime_error("block size is not a multiple of the value size");
  if (at + header_size(doc) + bytes > doc.bytes.size()) throw std::runtime_error("appended block past the end");
  out.resize(bytes / sizeof(T));
  // An empty array has no storage: memcpy's pointers must not be null even for 0 bytes.
  if (bytes > 0) std::memcpy(out.data(), doc.bytes.data() + at + header_size(doc), bytes);
  return out;
}

// End of the last appended block (where "</AppendedData>" must follow).
inline std::size_t appended_end(const VtkDocument& doc, const std::vector<const XmlElement*>& arrays) {
  std::size_t end = doc.raw_begin;
  for (const XmlElement* a : arrays) {
    const std::size_t at = doc.raw_begin + std::stoull(a->attr("offset"));
    end = std::max<std::size_t>(end, at + header_size(doc) + read_header(doc, at));
  }
  return end;
}

}  // namespace writer_test

#include "render/json_locations.h"

#include <vector>

namespace ab {

namespace {

// One open container while scanning.
struct Frame {
  bool object = false;
  int index = 0;    // arrays: index of the current element
  std::string key;  // objects: the current key
  bool expectKey = true;
};

std::string pathOf(const std::vector<Frame>& stack) {
  std::string p;
  for (const Frame& f : stack) p += "/" + (f.object ? f.key : std::to_string(f.index));
  return p;
}

}  // namespace

int lineDeeperThanLimit(const std::string& text) {
  int depth = 0, line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
    } else if (c == '"') {
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\')
          ++i;
        else if (text[i] == '\n')
          ++line;
      }
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      for (i += 2; i + 1 < text.size() && !(text[i] == '*' && text[i + 1] == '/'); ++i)
        if (text[i] == '\n') ++line;
      ++i;
    } else if (c == '{' || c == '[') {
      if (++depth > kMaxJsonDepth) return line;
    } else if (c == '}' || c == ']') {
      --depth;
    }
  }
  return 0;
}

JsonLocations::JsonLocations(const std::string& text) {
  std::vector<Frame> stack;
  int line = 1;
  // Records the line where a value starts (array elements; object values are recorded at their key).
  auto valueStarts = [&] {
    if (!stack.empty() && !stack.back().object) lines_.emplace(pathOf(stack), line);
  };
  lines_.emplace("", 1);
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
      while (i < text.size() && text[i] != '\n') ++i;
      --i;
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      for (i += 2; i + 1 < text.size() && !(text[i] == '*' && text[i + 1] == '/'); ++i)
        if (text[i] == '\n') ++line;
      ++i;
    } else if (c == '"') {
      std::string s;
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\' && i + 1 < text.size()) ++i;
        s += text[i];
      }
      if (!stack.empty() && stack.back().object && stack.back().expectKey) {
        stack.back().key = s;
        lines_.emplace(pathOf(stack), line);
      } else {
        valueStarts();
      }
    } else if (c == '{' || c == '[') {
      valueStarts();
      Frame f;
      f.object = c == '{';
      stack.push_back(f);
    } else if (c == '}' || c == ']') {
      if (!stack.empty()) stack.pop_back();
    } else if (c == ',') {
      if (!stack.empty()) {
        if (stack.back().object)
          stack.back().expectKey = true;
        else
          ++stack.back().index;
      }
    } else if (c == ':') {
      if (!stack.empty()) stack.back().expectKey = false;
    } else if (c != ' ' && c != '\t' && c != '\r') {
      // A number or literal: record it once, at its first character.
      if (i == 0 || std::string(",[: \t\r\n").find(text[i - 1]) != std::string::npos) valueStarts();
    }
  }
}

int JsonLocations::line(const std::string& pointer) const {
  std::string p = pointer;
  for (;;) {
    auto it = lines_.find(p);
    if (it != lines_.end()) return it->second;
    if (p.empty()) return 0;
    p = p.substr(0, p.rfind('/'));
  }
}

}  // namespace ab

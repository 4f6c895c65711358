// libFuzzer target: the bytes as a scene YAML, through packsim's scene parser.
//
// Input layout: the scene text, optionally followed by a NUL byte and "--set" overrides, one
// "key.path=value" a line (so the override path of parse_scene is fuzzed too). The contract
// under test (engine/scene/scene.hpp): bad input ends as a packsim::SceneError naming the key; any
// other exception, a crash, a hang or a leak is a finding. A scene that parses must also
// survive resolve_scene (auto values, cross-key checks: SceneError or values), and its
// scene_to_yaml text must parse back to the same YAML (what `packsim check` prints and what
// the packing file records as /scene@resolved).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "scene/resolve.hpp"
#include "scene/scene.hpp"

namespace {
[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz_scene_parser: %s\n", what.c_str());
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const auto nul = input.find('\0');
  const std::string yaml = input.substr(0, nul);
  std::vector<packsim::Override> overrides;
  try {
    if (nul != std::string::npos) {
      std::istringstream lines(input.substr(nul + 1));
      for (std::string line; std::getline(lines, line);)
        if (!line.empty()) overrides.push_back(packsim::parse_override(line));
    }
    packsim::Scene scene = packsim::parse_scene(yaml, overrides, "fuzz");
    const std::string text = packsim::scene_to_yaml(scene);
    packsim::Scene again;
    try {
      again = packsim::parse_scene(text, {}, "round trip");
    } catch (const packsim::SceneError& e) {
      finding(std::string("scene_to_yaml output does not parse back: ") + e.what() + "\n" + text);
    }
    if (packsim::scene_to_yaml(again) != text) finding("scene_to_yaml round trip differs:\n" + text);
    packsim::resolve_scene(scene);
    packsim::scene_to_yaml(scene);
  } catch (const packsim::SceneError&) {
    // the documented outcome of bad input
  }
  return 0;
}

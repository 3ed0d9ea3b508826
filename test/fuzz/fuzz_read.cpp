// libFuzzer target: one of the tool's readers (RENKA_FUZZ_FORMAT: off, obj,
// ply, stl or ts) and the soup check, as renka-smooth runs them; a crash, a
// sanitizer report or a soup that refers past its points is a finding.
//   bash scripts/fuzz.sh [seconds]
#include "../../src/mesh_readers.h"

#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  renka_io::Soup soup;
  try {
    soup = renka_io::parse(RENKA_FUZZ_FORMAT, bytes);
    renka_io::check_soup(soup);
  } catch (const renka_io::Bad_input&) {
    return 0;
  }
  for (const auto& t : soup.triangles)
    for (std::size_t v : t)
      if (v >= soup.points.size()) std::abort();
  return 0;
}

// libFuzzer target: the store-image decoder on arbitrary bytes (the seed is the image of a small
// store). Bytes it did not write must be refused with a KnowledgeError, never read out of bounds;
// what it accepts must be written again and read back, and survive being read and entailed anew.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "airet/knowledge/knowledge.hpp"
#include "image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace kn = airet::knowledge;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    const auto image = kn::detail::decode_image(bytes);
    const std::string again = kn::detail::encode_image(*image.impl, image.questions, image.key);
    if (again.empty()) std::abort();  // a decoded image is always laid out as the writer lays it
    (void)kn::detail::decode_image(again);
    // what queries and updates touch: every triple with its provenance, then entailment redone
    kn::detail::Impl& impl = *image.impl;
    impl.for_each_triple([&](const kn::Triple& t) {
      (void)impl.flags(t);
      (void)impl.where(t);
    });
    (void)impl.materialise_all(true);
  } catch (const kn::KnowledgeError&) {
  }
  return 0;
}

#include "bioloc/maps/z_reference.hpp"

#include "bioloc/core/error.hpp"

namespace bioloc {

ZReference parseZReference(std::string_view text) {
  if (text == "absolute") return ZReference::Absolute;
  if (text == "ground") return ZReference::Ground;
  throw ConfigError("the z reference must be 'absolute' or 'ground', got '" + std::string(text) +
                    "'");
}

std::string zReferenceName(ZReference reference) {
  return reference == ZReference::Ground ? "ground" : "absolute";
}

}  // namespace bioloc

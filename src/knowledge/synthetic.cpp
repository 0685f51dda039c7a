#include "airet/knowledge/synthetic.hpp"

#include <string>

namespace airet::knowledge {

std::string synthetic_store_turtle(std::size_t triples) {
  std::string out =
      "@prefix rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> .\n"
      "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
      "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
      "@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n"
      "@prefix airet: <http://purl.org/airet/ontology#> .\n"
      "@prefix lab: <http://purl.org/airet/airlab#> .\n"
      "airet:hasPart a owl:ObjectProperty , owl:TransitiveProperty ; owl:inverseOf airet:isPartOf "
      ".\n"
      "airet:isPartOf a owl:ObjectProperty .\n"
      "airet:width a owl:DatatypeProperty ; rdfs:range xsd:double .\n"
      "airet:mass a owl:DatatypeProperty ; rdfs:range xsd:double .\n";
  const std::size_t classes = 500;
  std::size_t count = 8;
  for (std::size_t c = 0; c < classes; ++c) {
    out += "airet:C" + std::to_string(c) + " a owl:Class";
    if (c > 0) {
      out += " ; rdfs:subClassOf airet:C" + std::to_string((c - 1) / 2);
      ++count;
    }
    out += " .\n";
    ++count;
  }
  // Each individual: type, width, mass, label, and a part link to the previous one in groups of
  // four (short transitive chains), i.e. 5 triples.
  for (std::size_t i = 0; count < triples; ++i) {
    const std::string name = "lab:I" + std::to_string(i);
    out += name + " a airet:C" + std::to_string((i * 7919) % classes) + " ;\n  airet:width \"" +
           std::to_string(0.01 * static_cast<double>(i % 97 + 1)) +
           "\"^^xsd:double ;\n  airet:mass \"" +
           std::to_string(0.1 * static_cast<double>(i % 13 + 1)) +
           "\"^^xsd:double ;\n  rdfs:label \"item " + std::to_string(i) + "\"";
    count += 4;
    if (i % 4 != 0) {
      out += " ;\n  airet:hasPart lab:I" + std::to_string(i - 1);
      ++count;
    }
    out += " .\n";
  }
  return out;
}

}  // namespace airet::knowledge

#pragma once
// IRIs of the vocabularies the knowledge room interprets (RDF, RDFS, OWL, XSD) and the Airet
// namespaces (docs/ontology.md describes the Airet terms).
#include <string_view>

namespace airet::knowledge::vocab {

inline constexpr std::string_view rdf = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";
inline constexpr std::string_view rdfs = "http://www.w3.org/2000/01/rdf-schema#";
inline constexpr std::string_view owl = "http://www.w3.org/2002/07/owl#";
inline constexpr std::string_view xsd = "http://www.w3.org/2001/XMLSchema#";
inline constexpr std::string_view airet = "http://purl.org/airet/ontology#";
inline constexpr std::string_view lab = "http://purl.org/airet/airlab#";
inline constexpr std::string_view cora = "http://purl.org/ieee1872-owl/cora#";
inline constexpr std::string_view corax = "http://purl.org/ieee1872-owl/corax#";
inline constexpr std::string_view rparts = "http://purl.org/ieee1872-owl/rparts#";

}  // namespace airet::knowledge::vocab

#include "airet/testkit/synthetic.hpp"

#include <algorithm>
#include <string>

namespace airet::testkit {

std::string synthetic_triples_turtle(std::size_t triples) {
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

}  // namespace airet::testkit

namespace airet::testkit {

std::string synthetic_airlab_store_turtle(std::size_t triples, std::string_view tbox) {
  std::string out(tbox);
  out +=
      "\n@prefix lab: <http://purl.org/airet/airlab#> .\n"
      "@prefix rparts: <http://purl.org/ieee1872-owl/rparts#> .\n";
  // Each file line holds about one triple; the TBox's own triples count roughly as its lines.
  std::size_t count = static_cast<std::size_t>(std::count(tbox.begin(), tbox.end(), '\n')) / 2;
  auto num = [](double v) { return "\"" + std::to_string(v) + "\"^^xsd:double"; };
  static constexpr const char* kComponents[] = {"Servomotor", "HardwareController",
                                                "SoftwareController", "MechanicalParts"};
  for (std::size_t r = 0; count < triples; ++r) {
    const std::string robot = "lab:Robot" + std::to_string(r);
    out += robot + " a owl:NamedIndividual , airet:TIAGoPlusPlus ;\n  rdfs:label \"robot " +
           std::to_string(r) + "\"@en ;\n  airet:hasArm " + robot + "Left , " + robot +
           "Right ;\n  airet:hasPart " + robot + "Torso .\n" + robot +
           "Torso a owl:NamedIndividual , airet:Torso .\n";
    count += 7;
    for (const char* side : {"Left", "Right"}) {
      const std::string arm = robot + side;
      const bool vacuum = (r + (side[0] == 'L' ? 0 : 1)) % 3 == 0;
      out += arm + " a owl:NamedIndividual , airet:Arm ;\n  airet:side \"" +
             (side[0] == 'L' ? std::string("left") : std::string("right")) +
             "\" ;\n  airet:armPayload " + num(2.0) + " ;\n  airet:hasGripper " + arm +
             "Gripper ;\n  rparts:robotActuatingPart " + robot +
             " ;\n  airet:hasHealth airet:Healthy ;\n  airet:hasComponent ";
      for (int c = 0; c < 4; ++c) out += std::string(c ? " , " : "") + arm + kComponents[c];
      out += " .\n" + arm + "Gripper a owl:NamedIndividual , airet:" +
             (vacuum ? "VacuumGripper" : "ServoElectricGripper") + " ;\n  airet:gripMaxWidth " +
             num(vacuum ? 0.04 : 0.15) + " ;\n  airet:gripPayload " + num(vacuum ? 1.0 : 1.5) +
             " ;\n  rparts:robotActuatingPart " + robot + " ;\n  airet:hasHealth airet:Healthy .\n";
      count += 11 + 6;
      // Prior nodes: one per arm (with the components below it) and one per gripper.
      out += "lab:E_" + arm.substr(4) + " a owl:NamedIndividual , airet:PriorOverPlans ;\n" +
             "  airet:valuePriorPlan " + num(1.0) + " ;\n  airet:priorOf " + arm +
             " ;\n  airet:hasPriorOverPlans ";
      for (int c = 0; c < 4; ++c)
        out += std::string(c ? " , " : "") + "lab:E_" + arm.substr(4) + kComponents[c];
      out += " .\n";
      count += 8;
      for (int c = 0; c < 4; ++c) {
        const std::string part = arm + kComponents[c];
        out += part + " a owl:NamedIndividual , airet:" + kComponents[c] +
               " ;\n  airet:hasHealth airet:Healthy .\nlab:E_" + part.substr(4) +
               " a owl:NamedIndividual , airet:PriorOverPlans ;\n  airet:valuePriorPlan " +
               num(0.99 + 0.001 * static_cast<double>(c)) + " ;\n  airet:failedPriorPlan " +
               num(0.03) + " ;\n  airet:priorOf " + part + " .\n";
        count += 9;
      }
      out += "lab:E_" + arm.substr(4) + "Gripper a owl:NamedIndividual , airet:PriorOverPlans ;\n" +
             "  airet:valuePriorPlan " + num(vacuum ? 0.98 : 0.99) + " ;\n  airet:priorOf " + arm +
             "Gripper .\n";
      count += 4;
    }
    // A few products per robot.
    for (int p = 0; p < 6; ++p) {
      const std::string product =
          "lab:Product" + std::to_string(r * 6 + static_cast<std::size_t>(p));
      out += product +
             " a owl:NamedIndividual , airet:" + (p % 2 ? "CylinderProduct" : "BoxProduct") +
             " ;\n  rdfs:label \"product " + std::to_string(r * 6 + static_cast<std::size_t>(p)) +
             "\"@en ;\n  airet:width " + num(0.02 + 0.01 * (p % 20)) + " ;\n  airet:height " +
             num(0.1 + 0.01 * p) + " ;\n  airet:depth " + num(0.07) + " ;\n  airet:mass " +
             num(0.1 * (p + 1)) + " ;\n  airet:hasMaterial airet:Cardboard .\n";
      count += 8;
    }
  }
  return out;
}

}  // namespace airet::testkit

#include "airet/testkit/synthetic.hpp"

#include <random>

#include <fmt/format.h>

namespace airet::testkit {

std::string synthetic_reasoner_store_turtle(std::size_t products, std::size_t robots,
                                            std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> reliability(0.95, 0.999);
  std::string out = R"(@prefix airet: <http://purl.org/airet/ontology#> .
@prefix gen: <http://purl.org/airet/generated#> .
@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .
)";
  auto node = [&](const std::string& name, double value, const std::string& of,
                  const std::string& children) {
    out += fmt::format(
        "gen:{} a airet:PriorOverPlans ; airet:valuePriorPlan \"{:.4f}\"^^xsd:double", name, value);
    if (!of.empty()) out += fmt::format(" ; airet:priorOf gen:{}", of);
    if (!children.empty()) out += " ; airet:hasPriorOverPlans " + children;
    out += " .\n";
  };
  // Shared grasp factors per gripper type and shape, as in the AIR-lab store.
  for (const char* grip : {"Vac", "Servo"})
    for (const char* shape : {"Box", "Cyl"}) {
      const std::string prod = fmt::format("E_{}{}Prod", grip, shape);
      node(prod + "Shape", reliability(rng), "", "");
      node(prod + "Action", reliability(rng), "", "");
      node(prod, 1.0, "", fmt::format("gen:{0}Shape , gen:{0}Action", prod));
    }
  const char* components[] = {"Servomotor", "HardwareController", "SoftwareController",
                              "MechanicalParts"};
  for (std::size_t r = 0; r < robots; ++r) {
    const std::string robot = fmt::format("Robot{}", r);
    const bool vacuum_left = r % 2 == 1;
    out += fmt::format(
        "gen:{0} a airet:TIAGoPlusPlus ; airet:hasArm gen:LeftArm{0} , gen:RightArm{0} ; "
        "airet:hasMobileBase gen:MobileBase{0} ; airet:hasPart gen:Camera{0} , gen:Battery{0} .\n"
        "gen:MobileBase{0} a airet:MobileBase .\n"
        "gen:Camera{0} a airet:RGBDCamera .\ngen:Battery{0} a airet:Battery .\n",
        robot);
    node("E_MobileBase" + robot, reliability(rng), "MobileBase" + robot, "");
    out += fmt::format(
        "gen:MoveBase{0} a airet:MoveBase ; airet:actionOf gen:{0} ; airet:usesMobileBase "
        "gen:MobileBase{0} ; airet:hasPriorOverPlans gen:E_MobileBase{0} .\n",
        robot);
    for (const char* side : {"Left", "Right"}) {
      const std::string arm = fmt::format("{}Arm{}", side, robot);
      const bool vacuum = vacuum_left && std::string(side) == "Left";
      const std::string gripper =
          fmt::format("{}Grip{}{}", vacuum ? "Vacuum" : "Servo", side, robot);
      std::string parts, children;
      for (const char* c : components) {
        const std::string part = fmt::format("{}{}{}", c, side, robot);
        out += fmt::format("gen:{} a airet:{} .\n", part, c);
        parts += (parts.empty() ? "gen:" : " , gen:") + part;
        children += (children.empty() ? "gen:E_" : " , gen:E_") + part;
        node("E_" + part, reliability(rng), part, "");
      }
      out += fmt::format(
          "gen:{} a airet:Arm ; airet:side \"{}\" ; airet:armPayload \"2.0\"^^xsd:double ; "
          "airet:hasGripper gen:{} ; airet:hasComponent {} .\n",
          arm, side[0] == 'L' ? "left" : "right", gripper, parts);
      out += vacuum ? fmt::format(
                          "gen:{} a airet:VacuumGripper ; airet:gripMinWidth "
                          "\"0.04\"^^xsd:double ; airet:gripPayload \"1.0\"^^xsd:double ; "
                          "airet:sealsMaterial airet:Cardboard , airet:Plastic .\n",
                          gripper)
                    : fmt::format(
                          "gen:{} a airet:ServoElectricGripper ; airet:gripMaxWidth "
                          "\"0.15\"^^xsd:double ; airet:gripPayload \"1.5\"^^xsd:double .\n",
                          gripper);
      node("E_" + arm, 1.0, arm, children);
      node("E_" + gripper, reliability(rng), gripper, "");
      const std::string grip = vacuum ? "Vac" : "Servo";
      for (const char* shape : {"Box", "Cylinder"}) {
        const std::string type = fmt::format("Pick{}{}", grip, shape);
        out += fmt::format(
            "gen:{0}{1}{2} a airet:{0} ; airet:actionOf gen:{1} ; airet:usesArm gen:{3} ; "
            "airet:usesGripper gen:{4} ; airet:hasPriorOverPlans gen:E_{3} , gen:E_{4} , "
            "gen:E_{5}{6}Prod .\n",
            type, robot, side, arm, gripper, grip, shape[0] == 'B' ? "Box" : "Cyl");
      }
      out += fmt::format(
          "gen:Place{0}{1} a airet:PlaceAction ; airet:actionOf gen:{0} ; airet:usesArm gen:{2} ; "
          "airet:usesGripper gen:{3} ; airet:hasPriorOverPlans gen:E_{2} , gen:E_{3} .\n",
          robot, side, arm, gripper);
    }
  }
  std::uniform_real_distribution<double> size(0.03, 0.25), mass(0.05, 1.6);
  for (std::size_t p = 0; p < products; ++p)
    out += fmt::format(
        "gen:Product{} a airet:{} ; airet:width \"{:.3f}\"^^xsd:double ; airet:height "
        "\"{:.3f}\"^^xsd:double ; airet:depth \"{:.3f}\"^^xsd:double ; airet:mass "
        "\"{:.3f}\"^^xsd:double ; airet:hasMaterial airet:{} .\n",
        p, p % 3 == 0 ? "CylinderProduct" : "BoxProduct", size(rng), size(rng), size(rng),
        mass(rng), p % 5 == 4 ? "Paper" : (p % 2 == 0 ? "Cardboard" : "Plastic"));
  return out;
}

std::string synthetic_prior_network_turtle(std::size_t nodes) {
  std::string text =
      "@prefix airet: <http://purl.org/airet/ontology#> .\n"
      "@prefix lab: <http://purl.org/airet/airlab#> .\n"
      "@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n"
      "lab:E_LeftArmTiago1 airet:hasPriorOverPlans lab:E_Big0 .\n";
  for (std::size_t i = 0; i < nodes; ++i) {
    text += fmt::format(
        "lab:E_Big{} a airet:PriorOverPlans ; airet:valuePriorPlan \"0.9999\"^^xsd:double", i);
    if (i + 1 < nodes) text += fmt::format(" ; airet:hasPriorOverPlans lab:E_Big{}", i + 1);
    if (i + 2 < nodes) text += fmt::format(" , lab:E_Big{}", i + 2);
    text += " .\n";
  }
  return text;
}

}  // namespace airet::testkit

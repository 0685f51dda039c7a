airet_add_room(knowledge
  SOURCES diagnostic.cpp literal.cpp knowledge_base.cpp entailment.cpp loader.cpp updates.cpp
          validate.cpp dl_check.cpp
          prescan.cpp update_text.cpp load_inputs.cpp image.cpp
  PRIVATE_DEPS PkgConfig::SERD PkgConfig::XXHASH airet_deferred_rdfxml tinyxml2::tinyxml2)  # raptor2 on first use

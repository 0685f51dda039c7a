#pragma once
// The knowledge room's public face: include this one header.
#include "airet/knowledge/diagnostic.hpp"
#include "airet/knowledge/dl_check.hpp"
#include "airet/knowledge/knowledge_base.hpp"
#include "airet/knowledge/vocabulary.hpp"

// raptor2 and the one libxml2 function the knowledge room calls, loaded on the first RDF/XML
// document (deferred.hpp says why). Each function has the signature of its declaration in
// <raptor2/raptor2.h> or <libxml/parser.h> and forwards to the real one.
#include <libxml/parser.h>
#include <raptor2/raptor2.h>

#include "deferred.hpp"

namespace {

void* raptor() {
  // SONAME of Debian 12's libraptor2-0 (raptor2 has kept .so.0 since 2011).
  static void* handle =
      airet::deferred::open_library("libraptor2.so.0", "RDF/XML loading", "libraptor2-0");
  return handle;
}

void* libxml2() {
  static void* handle = airet::deferred::open_library("libxml2.so.2", "RDF/XML loading", "libxml2");
  return handle;
}

template <class F>
F* raptor_fn(const char* name) {
  return airet::deferred::symbol<F>(raptor(), name);
}

}  // namespace

// The calls below are every raptor_* and xml* symbol src/knowledge references (`nm -u`); a new
// call that is not here fails the link, naming it.
extern "C" {

raptor_world* raptor_new_world_internal(unsigned int version_decimal) {
  static auto* real = raptor_fn<decltype(::raptor_new_world_internal)>("raptor_new_world_internal");
  return real(version_decimal);
}
int raptor_world_open(raptor_world* world) {
  static auto* real = raptor_fn<decltype(::raptor_world_open)>("raptor_world_open");
  return real(world);
}
int raptor_world_set_log_handler(raptor_world* world, void* user_data, raptor_log_handler handler) {
  static auto* real =
      raptor_fn<decltype(::raptor_world_set_log_handler)>("raptor_world_set_log_handler");
  return real(world, user_data, handler);
}
void raptor_world_set_generate_bnodeid_handler(raptor_world* world, void* user_data,
                                               raptor_generate_bnodeid_handler handler) {
  static auto* real = raptor_fn<decltype(::raptor_world_set_generate_bnodeid_handler)>(
      "raptor_world_set_generate_bnodeid_handler");
  real(world, user_data, handler);
}
raptor_parser* raptor_new_parser(raptor_world* world, const char* name) {
  static auto* real = raptor_fn<decltype(::raptor_new_parser)>("raptor_new_parser");
  return real(world, name);
}
void raptor_free_parser(raptor_parser* parser) {
  static auto* real = raptor_fn<decltype(::raptor_free_parser)>("raptor_free_parser");
  real(parser);
}
int raptor_parser_set_option(raptor_parser* parser, raptor_option option, const char* string,
                             int integer) {
  static auto* real = raptor_fn<decltype(::raptor_parser_set_option)>("raptor_parser_set_option");
  return real(parser, option, string, integer);
}
void raptor_parser_set_statement_handler(raptor_parser* parser, void* user_data,
                                         raptor_statement_handler handler) {
  static auto* real = raptor_fn<decltype(::raptor_parser_set_statement_handler)>(
      "raptor_parser_set_statement_handler");
  real(parser, user_data, handler);
}
void raptor_parser_set_namespace_handler(raptor_parser* parser, void* user_data,
                                         raptor_namespace_handler handler) {
  static auto* real = raptor_fn<decltype(::raptor_parser_set_namespace_handler)>(
      "raptor_parser_set_namespace_handler");
  real(parser, user_data, handler);
}
raptor_locator* raptor_parser_get_locator(raptor_parser* parser) {
  static auto* real = raptor_fn<decltype(::raptor_parser_get_locator)>("raptor_parser_get_locator");
  return real(parser);
}
int raptor_parser_parse_start(raptor_parser* parser, raptor_uri* uri) {
  static auto* real = raptor_fn<decltype(::raptor_parser_parse_start)>("raptor_parser_parse_start");
  return real(parser, uri);
}
int raptor_parser_parse_chunk(raptor_parser* parser, const unsigned char* buffer, size_t len,
                              int is_end) {
  static auto* real = raptor_fn<decltype(::raptor_parser_parse_chunk)>("raptor_parser_parse_chunk");
  return real(parser, buffer, len, is_end);
}
int raptor_locator_line(raptor_locator* locator) {
  static auto* real = raptor_fn<decltype(::raptor_locator_line)>("raptor_locator_line");
  return real(locator);
}
raptor_uri* raptor_new_uri(raptor_world* world, const unsigned char* uri_string) {
  static auto* real = raptor_fn<decltype(::raptor_new_uri)>("raptor_new_uri");
  return real(world, uri_string);
}
void raptor_free_uri(raptor_uri* uri) {
  static auto* real = raptor_fn<decltype(::raptor_free_uri)>("raptor_free_uri");
  real(uri);
}
unsigned char* raptor_uri_as_string(raptor_uri* uri) {
  static auto* real = raptor_fn<decltype(::raptor_uri_as_string)>("raptor_uri_as_string");
  return real(uri);
}
unsigned char* raptor_uri_as_counted_string(raptor_uri* uri, size_t* len_p) {
  static auto* real =
      raptor_fn<decltype(::raptor_uri_as_counted_string)>("raptor_uri_as_counted_string");
  return real(uri, len_p);
}
raptor_uri* raptor_namespace_get_uri(const raptor_namespace* ns) {
  static auto* real = raptor_fn<decltype(::raptor_namespace_get_uri)>("raptor_namespace_get_uri");
  return real(ns);
}
const unsigned char* raptor_namespace_get_prefix(const raptor_namespace* ns) {
  static auto* real =
      raptor_fn<decltype(::raptor_namespace_get_prefix)>("raptor_namespace_get_prefix");
  return real(ns);
}

void xmlSetExternalEntityLoader(xmlExternalEntityLoader f) {
  static auto* real = airet::deferred::symbol<decltype(::xmlSetExternalEntityLoader)>(
      libxml2(), "xmlSetExternalEntityLoader");
  real(f);
}

}  // extern "C"

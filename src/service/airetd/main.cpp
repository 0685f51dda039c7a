// airetd: the Airet service. Parses the command line and the configuration file, loads the
// knowledge (with its journal), listens, serves until SIGTERM. docs/service.md describes it.
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "airet/error.hpp"
#include "airet/service/config.hpp"
#include "airet/service/server.hpp"
#include "airet/service/service.hpp"
#include "data_dir.hpp"
#include "json_error.hpp"

namespace {

namespace fs = std::filesystem;
namespace svc = airet::service;

// A thousand clients need more descriptors than the usual soft limit of 1024.
void raise_descriptor_limit() {
  rlimit limit{};
  if (::getrlimit(RLIMIT_NOFILE, &limit) == 0 && limit.rlim_cur < limit.rlim_max) {
    limit.rlim_cur = limit.rlim_max;
    (void)::setrlimit(RLIMIT_NOFILE, &limit);
  }
}

// The port file is written whole or not at all: a reader never sees half a number.
void write_port_file(const fs::path& file, std::uint16_t port) {
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << port << '\n';
    if (!out) throw airet::Error(tmp.string() + ": cannot write the port file", "config");
  }
  fs::rename(tmp, file);
}

}  // namespace

int main(int argc, char** argv) {
  const auto started = std::chrono::steady_clock::now();
  CLI::App app{"airetd: the Airet service (reasoning, fault reports, knowledge, live events)"};
  std::vector<std::string> kb, catalogs;
  std::string journal, listen, token_file, config_file, port_file;
  std::optional<bool> open_reads;
  std::optional<unsigned> threads;
  app.add_option("--kb", kb, "Ontology/store files or folders, as for `airet` (several allowed)")
      ->check(CLI::ExistingPath);
  app.add_option("--catalog", catalogs, "Protégé catalog-v001.xml for owl:imports");
  app.add_option("--journal", journal,
                 "Update journal (default: the journal beside the last --kb path that is not the "
                 "shipped vocabulary)");
  app.add_option("--listen", listen,
                 "HOST:PORT to listen on (default 127.0.0.1:8787; port 0: any)");
  app.add_option("--token-file", token_file,
                 "Bearer tokens, one a line, in a file only its owner may read");
  app.add_option("--config", config_file, "YAML configuration (packaging/airetd.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--port-file", port_file, "Write the bound port here once listening");
  app.add_option("--open-reads", open_reads, "Serve reads without a token (true|false)");
  std::string tls_certificate, tls_key;
  app.add_option("--tls-cert", tls_certificate, "PEM certificate chain: serve HTTPS")
      ->check(CLI::ExistingFile);
  app.add_option("--tls-key", tls_key, "PEM private key of --tls-cert")->check(CLI::ExistingFile);
  app.add_option("--threads", threads, "IO threads (default 2)")->check(CLI::Range(1, 64));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    raise_descriptor_limit();
    svc::DaemonConfig config;
    config.service.error_document = [](const std::exception& e) {
      return airet::app::error_document(e);
    };
    if (!config_file.empty()) svc::read_config_file(config_file, config);
    if (!kb.empty()) config.service.kb.assign(kb.begin(), kb.end());
    if (!catalogs.empty()) config.service.catalogs.assign(catalogs.begin(), catalogs.end());
    if (!journal.empty()) config.service.journal = journal;
    try {
      const auto data = airet::app::data_directory();
      config.service.vocabulary = data / "ontology";
      if (config.service.missions.trees.empty()) config.service.missions.trees = data / "trees";
      if (config.service.missions.worlds.empty()) config.service.missions.worlds = data / "worlds";
    } catch (const std::exception&) {
      // no data directory: no path is the shipped vocabulary
    }
    if (!listen.empty()) svc::parse_listen(listen, config.server, "--listen");
    if (!token_file.empty()) config.token_file = token_file;
    if (!port_file.empty()) config.port_file = port_file;
    if (open_reads) config.server.open_reads = *open_reads;
    if (threads) config.server.threads = *threads;
    if (!tls_certificate.empty()) config.server.tls_certificate = tls_certificate;
    if (!tls_key.empty()) config.server.tls_key = tls_key;
    if (config.service.kb.empty()) {
      std::cerr << "airetd: --kb is required (or `kb:` in the --config file)\n";
      return 2;
    }
    if (config.token_file.empty()) {
      std::cerr << "airetd: --token-file is required (or `token_file:` in the --config file): "
                   "every write needs a bearer token\n";
      return 2;
    }
    config.server.tokens = svc::Tokens::load(config.token_file);
    svc::Service service(config.service);
    svc::Server server(service, config.server);
    if (!config.port_file.empty()) write_port_file(config.port_file, server.port());
    const double ready_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
            .count();
    std::cerr << "airetd: ready on " << (server.tls() ? "https" : "http") << "://"
              << config.server.host << ':' << server.port() << " in " << ready_ms
              << " ms (knowledge loaded in " << service.startup_ms() << " ms, version "
              << service.version() << ", journal " << service.journal().string() << ")\n"
              << std::flush;
    server.run();
    std::cerr << "airetd: stopped\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "airetd: " << e.what() << '\n';
    return 1;
  }
}

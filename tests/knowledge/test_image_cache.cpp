// The image cache (issue 10, "the AIR-lab store loads in <= 1 ms"): a load that asks the file
// system the same questions and gets the same answers takes the image of an earlier load, and
// that image is the same knowledge base, down to term ids, fact order, provenance, warnings and
// what later updates do to it. Anything that changes an answer (a byte of a file, a file more in
// a folder, a catalog), a damaged image or a cache folder others can write is noticed, and the
// files are parsed instead. The decoder refuses any byte string it did not write.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "image.hpp"
#include "kb_test_support.hpp"

using namespace airet::knowledge;
using namespace airet::knowledge::testing;
namespace fs = std::filesystem;

namespace {

fs::path repo(const std::string& relative) {
  return fs::path(AIRET_SOURCE_DIR) / relative;
}

std::vector<fs::path> airlab_store() {
  return {repo("ontology/airet.ttl"), repo("ontology/airet-constraints.ttl"),
          repo("worlds/airlab")};
}

LoadOptions cached_in(const TempDir& cache) {
  LoadOptions options;
  options.image_cache = cache.path();
  return options;
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

// Everything a user can read of a knowledge base, ids and order included (not timings).
std::string dump(const KnowledgeBase& kb) {
  std::ostringstream out;
  const Stats s = kb.stats();
  out << "stats " << s.asserted_triples << ' ' << s.inferred_triples << ' ' << s.terms << ' '
      << s.classes << ' ' << s.properties << ' ' << s.individuals << ' ' << s.files << '\n';
  for (TermId id = 1; id < s.terms; ++id) {
    const Term& t = kb.term(id);
    out << id << ' ' << static_cast<int>(t.kind) << ' ' << t.text << ' ' << t.datatype << ' '
        << t.language << ' ' << t.has_number << ' ' << t.number << '\n';
  }
  kb.for_each_fact([&](const Fact& f) {
    out << f.triple.subject << ' ' << f.triple.predicate << ' ' << f.triple.object << ' '
        << (f.origin == Origin::Asserted ? 'A' : 'I');
    if (const auto where = kb.location(f.triple)) out << ' ' << where->file << ':' << where->line;
    out << '\n';
  });
  for (const auto& d : kb.diagnostics()) out << "diagnostic " << d.to_string() << '\n';
  for (const auto& d : kb.validate()) out << "check " << d.to_string() << '\n';
  for (const auto& f : kb.loaded_files()) out << "file " << f.string() << '\n';
  for (const char* p : {"lab", "airet", "rdfs", "cora"})
    out << "prefix " << p << ' ' << kb.prefix_iri(p).value_or("-") << '\n';
  for (const char* name : {"Tiago1", "lab:Tiago2", "CerealBox1", "airet:hasPart", "Tiago"}) {
    out << "resolve " << name << ' ' << kb.resolve(name);
    for (const auto& n : kb.closest_names(name)) out << ' ' << n;
    out << '\n';
  }
  out << "version " << kb.version() << '\n';
  return out.str();
}

// The same updates on any knowledge base of the AIR-lab store: a fault, a new fact, a removal,
// and a schema change (which entails everything again).
void update(KnowledgeBase& kb) {
  kb.set(kb.require("ServomotorLeftTiago1"), kb.require("airet:hasHealth"),
         Value::resource(kb.require("airet:Failed")));
  kb.add(kb.require("Tiago2"), kb.iri(airet_iri("hasPart")),
         Value::resource(kb.iri(lab_iri("SpareGripper"))));
  (void)kb.clear(kb.require("CerealBox1"), kb.require("airet:width"));
  kb.add(kb.iri(airet_iri("Cart")), kb.iri("http://www.w3.org/2000/01/rdf-schema#subClassOf"),
         Value::resource(kb.require("airet:Gripper")));
}

// A small store in a folder of its own, which the tests change.
struct SmallStore {
  TempDir dir;
  fs::path tbox = dir.write("tbox.ttl", std::string(kPrefixes) +
                                            "airet:Robot a owl:Class .\n"
                                            "airet:Arm a owl:Class .\n"
                                            "airet:hasPart a owl:ObjectProperty ;\n"
                                            "  rdfs:range airet:Arm .\n");
  fs::path abox = dir.write("abox.ttl", std::string(kPrefixes) +
                                            "lab:R1 a airet:Robot ; airet:hasPart lab:A1 .\n"
                                            "lab:R1 rdfs:label \"robot one\"@en .\n");
};

std::vector<fs::path> image_files(const TempDir& cache) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(cache.path() / "kb"))
    if (e.path().extension() == ".kbi") out.push_back(e.path());
  return out;
}

}  // namespace

TEST(ImageCache, TheSecondLoadReadsTheImageAndIsTheSameKnowledgeBase) {
  TempDir cache;
  const auto parsed = KnowledgeBase::load(airlab_store(), cached_in(cache));
  EXPECT_TRUE(starts_with(parsed.stats().image_cache, "written to ")) << parsed.stats().image_cache;
  const auto read = KnowledgeBase::load(airlab_store(), cached_in(cache));
  EXPECT_TRUE(starts_with(read.stats().image_cache, "loaded from ")) << read.stats().image_cache;
  EXPECT_EQ(read.stats().entailment_ms, 0);
  const auto without = KnowledgeBase::load(airlab_store());
  EXPECT_EQ(without.stats().image_cache, "");
  EXPECT_EQ(dump(read), dump(parsed));
  EXPECT_EQ(dump(read), dump(without));
  EXPECT_GT(read.stats().asserted_triples, 2000U);
}

TEST(ImageCache, UpdatesAfterAnImageLoadDoWhatTheyDoAfterParsing) {
  TempDir cache;
  (void)KnowledgeBase::load(airlab_store(), cached_in(cache));
  auto read = KnowledgeBase::load(airlab_store(), cached_in(cache));
  ASSERT_TRUE(starts_with(read.stats().image_cache, "loaded from "));
  auto parsed = KnowledgeBase::load(airlab_store());
  update(read);
  update(parsed);
  EXPECT_EQ(dump(read), dump(parsed));
  // and snapshots of either come back to the same state
  const Snapshot snap = read.snapshot();
  update(read);
  read.restore(snap);
  EXPECT_EQ(dump(read), dump(parsed));
}

TEST(ImageCache, AJournalIsReplayedOnTopOfTheImage) {
  TempDir cache, journal_dir;
  const fs::path journal = journal_dir.path() / "updates.journal";
  {
    LoadOptions options;
    options.journal = journal;
    auto kb = KnowledgeBase::load(airlab_store(), options);
    kb.set(kb.require("ServomotorLeftTiago1"), kb.require("airet:hasHealth"),
           Value::resource(kb.require("airet:Failed")));
  }
  LoadOptions options = cached_in(cache);
  options.journal = journal;
  const auto first = KnowledgeBase::load(airlab_store(), options);
  const auto second = KnowledgeBase::load(airlab_store(), options);
  EXPECT_TRUE(starts_with(second.stats().image_cache, "loaded from "));
  EXPECT_EQ(dump(second), dump(first));
  EXPECT_EQ(
      second.object(second.require("ServomotorLeftTiago1"), second.require("airet:hasHealth")),
      second.require("airet:Failed"));
}

TEST(ImageCache, EveryChangeToWhatWasReadIsNoticed) {
  SmallStore store;
  TempDir cache;
  const std::vector<fs::path> paths{store.dir.path()};
  bool first = true;
  auto expect_parsed_again = [&](const char* what) {
    const auto kb = KnowledgeBase::load(paths, cached_in(cache));
    const std::string status = kb.stats().image_cache;
    EXPECT_TRUE(starts_with(
        status, first ? "written to " : "stale: what it was made from changed; written to "))
        << what << ": " << status;
    first = false;
    EXPECT_EQ(dump(kb), dump(KnowledgeBase::load(paths))) << what;
    const auto again = KnowledgeBase::load(paths, cached_in(cache));
    EXPECT_TRUE(starts_with(again.stats().image_cache, "loaded from ")) << what;
  };
  expect_parsed_again("first load");
  // one byte of a file: same size, and its time put back (what is read counts, not stat data)
  const auto size = fs::file_size(store.abox);
  const auto time = fs::last_write_time(store.abox);
  std::string text = std::string(kPrefixes) + "lab:R1 a airet:Robot ; airet:hasPart lab:A2 .\n" +
                     "lab:R1 rdfs:label \"robot one\"@en .\n";
  store.dir.write("abox.ttl", text);
  fs::last_write_time(store.abox, time);
  ASSERT_EQ(fs::file_size(store.abox), size);
  expect_parsed_again("a byte changed");
  EXPECT_NE(KnowledgeBase::load(paths, cached_in(cache)).resolve("lab:A2"), kNoTerm);
  store.dir.write("more.ttl", std::string(kPrefixes) + "lab:R2 a airet:Robot .\n");
  expect_parsed_again("a file more in the folder");
  fs::remove(store.dir.path() / "more.ttl");
  expect_parsed_again("a file less");
  store.dir.write("catalog-v001.xml", "<catalog/>\n");
  expect_parsed_again("a catalog beside the files");
  store.dir.write("catalog-v001.xml",
                  "<catalog><uri name=\"http://x.org/y\" uri=\"y.ttl\"/></catalog>\n");
  expect_parsed_again("the catalog's content");
  // files that are not knowledge do not count
  store.dir.write("notes.yaml", "a: 1\n");
  EXPECT_TRUE(starts_with(KnowledgeBase::load(paths, cached_in(cache)).stats().image_cache,
                          "loaded from "));
}

TEST(ImageCache, OptionsAndTheWorkingFolderNameTheirOwnImage) {
  SmallStore store;
  TempDir cache, other;
  // the same relative path from two folders: two stores, two images
  struct BackToWhereItWas {
    fs::path was = fs::current_path();
    ~BackToWhereItWas() { fs::current_path(was); }
  } guard;
  fs::current_path(store.dir.path());
  (void)KnowledgeBase::load({"abox.ttl"}, cached_in(cache));
  other.write("abox.ttl", std::string(kPrefixes) + "lab:R9 a airet:Robot .\n");
  fs::current_path(other.path());
  const auto here = KnowledgeBase::load({"abox.ttl"}, cached_in(cache));
  fs::current_path(guard.was);
  EXPECT_TRUE(starts_with(here.stats().image_cache, "written to ")) << here.stats().image_cache;
  EXPECT_NE(here.resolve("lab:R9"), kNoTerm);
  EXPECT_EQ(here.resolve("lab:A1"), kNoTerm);
  // an option that changes what is read: its own image
  LoadOptions no_imports = cached_in(cache);
  no_imports.follow_imports = false;
  (void)KnowledgeBase::load({store.dir.path()}, cached_in(cache));
  EXPECT_TRUE(starts_with(KnowledgeBase::load({store.dir.path()}, no_imports).stats().image_cache,
                          "written to "));
  EXPECT_EQ(image_files(cache).size(), 4U);
}

TEST(ImageCache, AnImportResolvedDifferentlyIsNoticed) {
  TempDir dir, cache;
  const fs::path main =
      dir.write("main.ttl", std::string(kPrefixes) +
                                "<http://example.org/main> a owl:Ontology ; owl:imports "
                                "<http://example.org/lib> .\nlab:R1 a airet:Robot .\n");
  const std::vector<fs::path> paths{main};
  const auto unresolved = KnowledgeBase::load(paths, cached_in(cache));
  ASSERT_EQ(unresolved.diagnostics().size(), 1U);  // a warning: the import is not loaded
  EXPECT_TRUE(starts_with(unresolved.stats().image_cache, "written to "));
  dir.write("lib.ttl",
            std::string(kPrefixes) +
                "<http://example.org/lib> a owl:Ontology .\nairet:Robot a owl:Class .\n");
  const auto resolved = KnowledgeBase::load(paths, cached_in(cache));
  EXPECT_TRUE(starts_with(resolved.stats().image_cache, "stale: ")) << resolved.stats().image_cache;
  EXPECT_TRUE(resolved.diagnostics().empty());
  EXPECT_EQ(resolved.stats().files, 2U);
}

TEST(ImageCache, ADamagedImageIsParsedAgain) {
  SmallStore store;
  TempDir cache;
  const std::vector<fs::path> paths{store.dir.path()};
  (void)KnowledgeBase::load(paths, cached_in(cache));
  const auto images = image_files(cache);
  ASSERT_EQ(images.size(), 1U);
  std::string bytes;
  {
    std::ifstream in(images[0], std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto write = [&](const std::string& b) { std::ofstream(images[0], std::ios::binary) << b; };
  const std::string expected = dump(KnowledgeBase::load(paths));
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x20;
  write(flipped);
  auto kb = KnowledgeBase::load(paths, cached_in(cache));
  EXPECT_TRUE(starts_with(kb.stats().image_cache, "damaged (its digest differs); written to "))
      << kb.stats().image_cache;
  EXPECT_EQ(dump(kb), expected);
  write(bytes.substr(0, bytes.size() - 1));
  kb = KnowledgeBase::load(paths, cached_in(cache));
  EXPECT_EQ(dump(kb), expected);
  EXPECT_FALSE(starts_with(kb.stats().image_cache, "loaded")) << kb.stats().image_cache;
  write("AIRETKB\nnot an image");
  kb = KnowledgeBase::load(paths, cached_in(cache));
  EXPECT_EQ(dump(kb), expected);
  // each of these loads wrote the image again: the next one reads it
  EXPECT_TRUE(starts_with(KnowledgeBase::load(paths, cached_in(cache)).stats().image_cache,
                          "loaded from "));
}

TEST(ImageCache, ALinkOrAFolderOthersCanWriteIsNotTrusted) {
  SmallStore store;
  TempDir cache;
  const std::vector<fs::path> paths{store.dir.path()};
  (void)KnowledgeBase::load(paths, cached_in(cache));
  const fs::path image = image_files(cache).at(0);
  const fs::path elsewhere = cache.path() / "elsewhere.bin";
  fs::rename(image, elsewhere);
  fs::create_symlink(elsewhere, image);
  auto kb = KnowledgeBase::load(paths, cached_in(cache));
  EXPECT_TRUE(starts_with(kb.stats().image_cache, "unreadable (")) << kb.stats().image_cache;
  EXPECT_NE(kb.stats().image_cache.find("; written to "), std::string::npos);
  EXPECT_FALSE(fs::is_symlink(image));  // replaced by a file of its own
  ::chmod((cache.path() / "kb").c_str(), 0777);
  kb = KnowledgeBase::load(paths, cached_in(cache));
  EXPECT_TRUE(starts_with(kb.stats().image_cache, "not used: ")) << kb.stats().image_cache;
  EXPECT_EQ(dump(kb), dump(KnowledgeBase::load(paths)));
  ::chmod((cache.path() / "kb").c_str(), 0700);
  // kb/ itself a link (to a private folder of this user's): not followed
  TempDir elsewhere_dir;
  ::chmod(elsewhere_dir.path().c_str(), 0700);
  fs::rename(cache.path() / "kb", cache.path() / "kb.moved");
  fs::create_directory_symlink(elsewhere_dir.path(), cache.path() / "kb");
  kb = KnowledgeBase::load(paths, cached_in(cache));
  EXPECT_TRUE(starts_with(kb.stats().image_cache, "not used: ")) << kb.stats().image_cache;
  EXPECT_TRUE(fs::is_empty(elsewhere_dir.path()));
}

TEST(ImageCache, ALoadWithErrorsLeavesNoImage) {
  TempDir dir, cache;
  dir.write("bad.ttl", std::string(kPrefixes) + "lab:R1 a airet:Robot\n");  // no final dot
  LoadOptions options = cached_in(cache);
  options.throw_on_error = false;
  const auto kb = KnowledgeBase::load({dir.path()}, options);
  EXPECT_TRUE(has_errors(kb.diagnostics()));
  EXPECT_EQ(kb.stats().image_cache, "not written: the load had errors");
  EXPECT_TRUE(image_files(cache).empty());
  options.throw_on_error = true;
  EXPECT_THROW((void)KnowledgeBase::load({dir.path()}, options), KnowledgeError);
}

TEST(ImageCache, OnlyAnEmptyKnowledgeBaseTakesAnImage) {
  SmallStore store;
  TempDir cache;
  (void)KnowledgeBase::load({store.dir.path()}, cached_in(cache));
  KnowledgeBase kb;
  kb.load_text(std::string(kPrefixes) + "lab:X a airet:Robot .\n", Syntax::Turtle, "x.ttl");
  kb.load_paths({store.dir.path()}, cached_in(cache));
  EXPECT_TRUE(starts_with(kb.stats().image_cache, "not used: ")) << kb.stats().image_cache;
  EXPECT_NE(kb.resolve("lab:X"), kNoTerm);
  EXPECT_NE(kb.resolve("lab:R1"), kNoTerm);
}

TEST(ImageCache, TheOldestImagesGoFirst) {
  TempDir dir, cache;
  std::vector<fs::path> files;
  const auto start = fs::file_time_type::clock::now() - std::chrono::hours(1);
  for (std::size_t i = 0; i < detail::ImageCache::kMaxImages + 3; ++i) {
    files.push_back(
        dir.write("s" + std::to_string(i) + ".ttl",
                  std::string(kPrefixes) + "lab:R" + std::to_string(i) + " a airet:Robot .\n"));
    const auto kb = KnowledgeBase::load({files.back()}, cached_in(cache));
    // image i is i seconds newer than image 0 (file times are too coarse to tell them apart)
    const std::string status = kb.stats().image_cache;
    ASSERT_TRUE(starts_with(status, "written to ")) << status;
    fs::last_write_time(status.substr(std::string("written to ").size()),
                        start + std::chrono::seconds(i));
  }
  EXPECT_EQ(image_files(cache).size(), detail::ImageCache::kMaxImages);
  // the three oldest are gone, the others are read (newest first: reading writes nothing)
  for (std::size_t i = files.size(); i-- > 0;) {
    const std::string status =
        KnowledgeBase::load({files[i]}, cached_in(cache)).stats().image_cache;
    EXPECT_TRUE(starts_with(status, i >= 3 ? "loaded from " : "written to "))
        << i << ": " << status;
  }
}

TEST(ImageCache, LoadsOnThreadsShareOneCache) {
  TempDir cache;
  const std::string expected = dump(KnowledgeBase::load(airlab_store()));
  std::vector<std::string> dumps(4);
  std::vector<std::vector<std::string>> statuses(dumps.size());
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < dumps.size(); ++t)
    threads.emplace_back([&, t] {
      for (int round = 0; round < 3; ++round) {
        const auto kb = KnowledgeBase::load(airlab_store(), cached_in(cache));
        statuses[t].push_back(kb.stats().image_cache);
        dumps[t] = dump(kb);
      }
    });
  for (auto& th : threads) th.join();
  for (const auto& d : dumps) EXPECT_EQ(d, expected);
  EXPECT_EQ(image_files(cache).size(), 1U);
  std::size_t read = 0;
  for (const auto& of_thread : statuses)
    for (const auto& status : of_thread) {
      EXPECT_TRUE(starts_with(status, "loaded from ") || starts_with(status, "written to "))
          << status;
      read += starts_with(status, "loaded from ") ? 1 : 0;
    }
  EXPECT_GE(read, 4U);  // a thread's later rounds find the image one of them wrote
}

// ---- the decoder on its own

namespace {
detail::DecodedImage decoded_airlab(std::string* payload) {
  TempDir cache;
  const auto kb = KnowledgeBase::load(airlab_store(), cached_in(cache));
  std::string status;
  const auto opened = detail::ImageCache::open(cache.path(), &status);
  if (!opened) throw std::runtime_error("the image cache was not opened: " + status);
  auto impl = opened->load(detail::image_key(airlab_store(), cached_in(cache)), &status);
  if (!impl) throw std::runtime_error("the AIR-lab image was not read: " + status);
  *payload = detail::encode_image(*impl, {}, "key");
  return detail::decode_image(*payload);
}
}  // namespace

TEST(ImageDecoder, WritingADecodedImageGivesTheSameBytes) {
  std::string payload;
  const auto image = decoded_airlab(&payload);
  ASSERT_FALSE(payload.empty());
  EXPECT_EQ(image.key, "key");
  EXPECT_EQ(detail::encode_image(*image.impl, image.questions, image.key), payload);
}

TEST(ImageDecoder, RefusesEveryCutAndSurvivesEveryFlip) {
  std::string payload;
  (void)decoded_airlab(&payload);
  ASSERT_GT(payload.size(), 1000U);
  // every cut refused (the image ends exactly where the writer stopped)
  for (std::size_t cut = 0; cut < payload.size(); cut += 1 + cut / 16)
    EXPECT_THROW((void)detail::decode_image(std::string_view(payload).substr(0, cut)),
                 KnowledgeError)
        << cut;
  // a changed byte: refused or decoded, never read out of bounds (the sanitizer run checks)
  std::mt19937 rng(7);
  std::size_t refused = 0;
  for (int i = 0; i < 400; ++i) {
    std::string damaged = payload;
    damaged[rng() % damaged.size()] ^= static_cast<char>(1 + rng() % 255);
    try {
      (void)detail::decode_image(damaged);
    } catch (const KnowledgeError&) {
      ++refused;
    }
  }
  EXPECT_GT(refused, 0U);
}

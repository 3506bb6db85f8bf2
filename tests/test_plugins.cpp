// The plugin loader: a plugin registers its classes with its file recorded as their owner, a
// deck loads plugins by path relative to itself, and every way a plugin can be wrong is a
// one-line error naming the file. The test plugins are built from tests/plugins/.
#include <catch2/catch.hpp>

#include <filesystem>

#include "core/plugin_api.hpp"
#include "core/plugin_loader.hpp"
#include "io/schema_doc.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using trestle::InputError;
using trestle::Registries;
using trestle::load_plugin;

std::string canonical(const char* path) { return fs::canonical(path).string(); }

// The message of the InputError `f` throws; fails when it throws none.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find('\n') == std::string::npos);
    return e.what();
  }
  FAIL("no InputError");
  return {};
}

const std::string deck_with_marker = R"(<trestle version="1">
  <plugin file="PLUGIN"/>
  <model dimension="2"><node id="a"/><test_marker count="3"/></model>
</trestle>
)";

std::string with_plugin(std::string text, const std::string& file) {
  text.replace(text.find("PLUGIN"), 6, file);
  return text;
}

}  // namespace

TEST_CASE("a plugin's classes are registered as the plugin's, once") {
  Registries r = trestle::test::builtin();
  load_plugin(MARKER_PLUGIN, r);
  REQUIRE(r.model_items.find("test_marker"));
  CHECK(r.model_items.origin("test_marker") == canonical(MARKER_PLUGIN));
  CHECK(r.model_items.origin("node") == "trestle");
  load_plugin(MARKER_PLUGIN, r);  // the same file again: nothing to do, no clash
  CHECK(r.plugins.size() == 1);
}

TEST_CASE("a missing plugin file is an error naming the file") {
  Registries r;
  const auto e = error_of([&] { load_plugin("/nonexistent/plugin.so", r); });
  CHECK_THAT(e, Contains("plugin '/nonexistent/plugin.so'") && Contains("no such file"));
}

TEST_CASE("a file that is not a shared library is an error with the loader's reason") {
  Registries r;
  const std::string not_library = trestle::test::source_path("tests/plugins/marker_plugin.cpp");
  const auto e = error_of([&] { load_plugin(not_library, r); });
  CHECK_THAT(e, Contains(not_library) && Contains("not a loadable shared library"));
}

TEST_CASE("a library without the entry points is an error naming the missing one") {
  Registries r;
  const auto e = error_of([&] { load_plugin(NO_ENTRY_PLUGIN, r); });
  CHECK_THAT(e, Contains(NO_ENTRY_PLUGIN) && Contains("no entry point trestle_plugin_abi_version()"));
}

TEST_CASE("a plugin built for another ABI version is refused, saying both versions") {
  Registries r;
  const auto e = error_of([&] { load_plugin(WRONG_ABI_PLUGIN, r); });
  const auto v = std::to_string(TRESTLE_PLUGIN_ABI_VERSION);
  CHECK_THAT(e, Contains(WRONG_ABI_PLUGIN) && Contains("ABI version " + std::to_string(TRESTLE_PLUGIN_ABI_VERSION + 1)) &&
                    Contains("loads version " + v));
  CHECK(r.plugins.empty());
}

TEST_CASE("two plugins registering one name is an error naming both, and adds nothing") {
  Registries r;
  load_plugin(MARKER_PLUGIN, r);
  const auto e = error_of([&] { load_plugin(CLASHING_PLUGIN, r); });
  CHECK_THAT(e, Contains("model item 'test_marker' is registered twice") && Contains(canonical(MARKER_PLUGIN)) &&
                    Contains(canonical(CLASHING_PLUGIN)));
  CHECK(r.plugins.size() == 1);
  CHECK(r.model_items.origin("test_marker") == canonical(MARKER_PLUGIN));
}

TEST_CASE("a deck loads a plugin by a path relative to itself, for that deck only") {
  const fs::path dir = fs::path(MARKER_PLUGIN).parent_path();
  const std::string text = with_plugin(deck_with_marker, fs::path(MARKER_PLUGIN).filename().string());
  const trestle::Deck d = trestle::read_deck_text((dir / "deck.xml").string(), text, trestle::test::builtin());
  CHECK(d.model->n_nodes() == 1);
  CHECK_FALSE(trestle::test::builtin().model_items.find("test_marker"));
}

TEST_CASE("a plugin error in a deck points at the file attribute") {
  const std::string text = with_plugin(deck_with_marker, "missing.so");
  const auto e = error_of([&] { trestle::read_deck_text("/tmp/deck.xml", text, trestle::test::builtin()); });
  CHECK_THAT(e, Contains("/tmp/deck.xml:2:11: plugin '/tmp/missing.so': no such file"));
}

TEST_CASE("the deck reference shows the classes of loaded plugins and where they come from") {
  Registries r = trestle::test::builtin();
  load_plugin(MARKER_PLUGIN, r);
  const std::string doc = trestle::deck_reference_markdown(r);
  CHECK_THAT(doc, Contains("### `<test_marker>`") &&
                      Contains("From the plugin `" + fs::path(MARKER_PLUGIN).filename().string() + "`"));
  CHECK_THAT(doc, Contains("### `<plugin>`"));
}

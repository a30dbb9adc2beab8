// A scene fuzzer: random mutations of every shipped scene (values of other types, out of range,
// huge, NaN and infinite; keys dropped, duplicated and misspelt; lines swapped; random bytes).
// Every outcome must be a valid scene or one bics::Error with a one-line message naming the file
// (what `bics check` prints before exiting with status 1): never another exception, a crash or a
// hang (ctest's timeout).
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "bics/scene/scene.hpp"
#include "bics/util/error.hpp"

using namespace bics;

namespace {
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> l;
  std::stringstream ss(text);
  for (std::string x; std::getline(ss, x);) l.push_back(x);
  return l;
}
std::string join(const std::vector<std::string>& l) {
  std::string t;
  for (const auto& x : l) t += x + "\n";
  return t;
}

std::string mutate(const std::string& text, std::mt19937_64& gen) {
  std::vector<std::string> l = lines_of(text);
  if (l.empty()) return text;
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(gen); };
  static const std::vector<std::string> values = {
      "nan",  "inf",         "-inf",          "1e308",      "-1e308",      "0",
      "-1",   "1e-320",      "\"text\"",      "true",       "[1, 2]",      "[]",
      "{}",   "[nan, 0, 0]", "[1e300, 0, 0]", "2147483648", "-2147483649", "3.5",
      "\"\"", "[0, 0]",      "[\"a\", 0, 0]", "1979-05-27", "0x10"};
  const int kind = int(pick(8));
  const std::size_t i = pick(l.size());
  const auto eq = l[i].find('=');
  switch (kind) {
    case 0:  // a value of another type or range
    case 1:
      if (eq != std::string::npos) l[i] = l[i].substr(0, eq + 1) + " " + values[pick(values.size())];
      break;
    case 2:  // a key dropped
      l.erase(l.begin() + long(i));
      break;
    case 3:  // a key duplicated
      l.insert(l.begin() + long(i), l[i]);
      break;
    case 4:  // a key misspelt
      if (eq != std::string::npos && eq > 1) l[i][pick(eq - 1)] = 'q';
      break;
    case 5:  // two lines swapped
      std::swap(l[i], l[pick(l.size())]);
      break;
    case 6: {  // random bytes in a line
      std::string& s = l[i];
      const std::size_t n = 1 + pick(4);
      for (std::size_t k = 0; k < n && !s.empty(); ++k) s[pick(s.size())] = char(pick(256));
      break;
    }
    default:  // a table header duplicated or cut
      if (!l[i].empty() && l[i][0] == '[')
        l[i] = l[i].substr(0, l[i].size() / 2);
      else
        l.insert(l.begin() + long(i), "[numerics]");
  }
  return join(l);
}
}  // namespace

TEST_CASE("Scene fuzzer: every mutation of a shipped scene is valid or one clear error", "[scene][slow]") {
  std::vector<std::pair<std::string, std::string>> scenes;
  for (const auto& e : std::filesystem::directory_iterator(BICS_SOURCE_DIR "/data/scenes")) {
    if (e.path().extension() != ".toml") continue;
    std::ifstream in(e.path());
    std::stringstream ss;
    ss << in.rdbuf();
    scenes.emplace_back(e.path().filename().string(), ss.str());
  }
  REQUIRE(scenes.size() >= 8);
  std::mt19937_64 gen(20261221);
  int valid = 0, refused = 0;
  const int cases = 1500;
  for (int c = 0; c < cases; ++c) {
    const auto& [name, text] = scenes[std::size_t(c) % scenes.size()];
    std::string t = text;
    const int n = 1 + int(gen() % 3);
    for (int k = 0; k < n; ++k) t = mutate(t, gen);
    try {
      scene::parse_scene(t, name);
      ++valid;
    } catch (const Error& e) {
      const std::string m = e.what();
      INFO("case " << c << " of " << name << ":\n" << t << "\nmessage: " << m);
      CHECK(!m.empty());
      CHECK(m.find('\n') == std::string::npos);
      CHECK(m.rfind(name, 0) == 0);  // it names the file
      ++refused;
    } catch (const std::exception& e) {
      FAIL("case " << c << " of " << name << " threw a " << typeid(e).name() << " (not bics::Error): " << e.what()
                   << "\n"
                   << t);
    }
  }
  std::printf("scene fuzzer: %d cases, %d valid, %d refused with one clear error\n", cases, valid, refused);
  CHECK(valid + refused == cases);
  CHECK(refused > cases / 2);  // most mutations break a scene
  CHECK(valid > 0);
}

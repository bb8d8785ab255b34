// SPDX-License-Identifier: MIT
// A miscompile of GCC 12.2 (Debian 12) at -O2, found by the BM-3 harness (corpus/README.md,
// toolchain-gcc12-slp-float-roundtrip): the basic-block SLP vectorizer drops the float rounding of
// x = (double)(float)x, y = (double)(float)y on the first two double members of the elements of a
// vector copied from a const reference. The project compiles everything with
// -fno-tree-slp-vectorize under GCC (CMakeLists.txt); this program, built with the project's
// flags, exits 1 if they still miscompile it. Built with plain -O2 it shows the bug.
#include <cstdio>
#include <vector>

namespace {

enum class Kind : unsigned char { a, b };
struct Element {
  double x = 0;
  double y = 0;
  Kind kind = Kind::a;
  double c = 0;
};
struct Holder {
  std::vector<float> shape;
  double mass = 0;
  std::vector<Element> elements;
};

[[gnu::noinline]] Holder rounded(const Holder& in) {
  Holder out = in;
  out.mass = static_cast<float>(in.mass);
  for (Element& e : out.elements) {
    e.x = static_cast<float>(e.x);
    e.y = static_cast<float>(e.y);
    e.c = static_cast<float>(e.c);
  }
  return out;
}

}  // namespace

int main() {
  Holder h;
  h.elements.push_back({0.1, 0.3, Kind::b, 48.1});
  const Holder r = rounded(h);
  const Element& e = r.elements[0];
  const bool ok = e.x == static_cast<double>(0.1f) && e.y == static_cast<double>(0.3f) &&
                  e.c == static_cast<double>(48.1f);
  std::printf("(double)(float) round trips: x %.17g, y %.17g, c %.17g: %s\n", e.x, e.y, e.c,
              ok ? "rounded (correct)" : "NOT rounded (miscompiled)");
  return ok ? 0 : 1;
}

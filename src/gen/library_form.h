// The includable library form (`emit --as library`), made to compose in the
// manner of lygia: every global name the templates define is prefixed in
// one pass over the assembled source (ng_ -> <prefix>, NG_ -> <PREFIX>, Ng
// -> its camel case, e.g. n2_, N2_, N2), so any number of libraries of
// different variants and prefixes live in one shader, and templates added
// later are covered without edits; the guard is named after the prefix and
// the variant. Every sampler and buffer the templates declare gets its own
// <PREFIX><NAME>_SET and <PREFIX><NAME>_BINDING macros, #ifndef-defaulted
// so an includer may define them first, placed by `emit --set/--binding`;
// the header comment lists them. The shader forms never pass through here,
// so their output is unchanged.
#pragma once

#include <string>
#include <vector>

#include "gen/generate.h"
#include "variant/variant.h"

namespace noisegen {

// A descriptor the library needs, where it goes by default.
struct LibraryResource {
  std::string name;      // "tables", or a lookup texture: "factor", "perm2d", ...
  std::string glslName;  // as declared, before prefixing: "ng_tables", "ng_factor_texture"
  std::string kind;      // "uniform buffer" or "sampler2D"
  int set = 0;
  int binding = 0;
};

// The resources the variant's library declares, in binding order: the
// tables uniform buffer (when read), then the lookup textures; numbered
// from the first binding on, with GlslOptions' placements applied.
std::vector<LibraryResource> libraryResources(const Variant& variant, const GlslOptions& options);

// "ng_factor_texture" -> "factor" (ng_ and a _texture or _table suffix dropped).
std::string resourceName(const std::string& glslName);

// The library's guard macro: <PREFIX>LIBRARY_<variant name>.
std::string libraryGuard(const Variant& variant, const std::string& prefix);

// The header comment's list of bindings, one "//" line each.
std::string bindingComment(const Variant& variant, const GlslOptions& options);

// Every sampler or buffer declaration's set and binding as the resource's own
// #ifndef-defaulted macros (the default: what the template wrote, or the
// placement the options give it).
std::string placeResources(const std::string& source, const GlslOptions& options);

// Every identifier token starting ng_, NG_ or Ng<Upper> renamed for `prefix`
// (identity for the default ng_).
std::string prefixNames(const std::string& source, const std::string& prefix);

}  // namespace noisegen

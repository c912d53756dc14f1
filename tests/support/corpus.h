// The corpus header: one grammar for what every corpus file says the compiler must do with it.
//
// Why one parser: the book corpus (sidecar `.manifest` files) and the real-world corpus (`//!`
// lines inside the `.cg` file) grew two readers that disagreed on details (comments, colons,
// unknown keys silently ignored). Both now read through parseCorpusHeader, and a line it cannot
// read is reported, so a typo in a header fails the test instead of dropping a check.
//
// Grammar
// -------
// A header is a list of directive lines. Where they live:
//   - in a `.cg` file: every line that starts with `//!` (at column 0); the rest of the file is
//     Cg source. Use this for new corpus files.
//   - in a sidecar `<base>.manifest` (the book corpus, whose `.cg` files stay as printed, so
//     their line numbers match the book): every line that is not blank.
// In both, `#` starts a comment that runs to the end of the line. After the prefix:
//
//   directive  := KEY [':'] ARGS          (the colon after the key is optional)
//
//   title: TEXT                           free text, not checked
//   book-lines: TEXT                      free text (seed lines of the book), not checked
//   vertex: ENTRY                         compile ENTRY with the vertex profiles; must succeed
//   fragment: ENTRY                       compile ENTRY with the fragment profiles; must succeed
//   link: VENTRY [FILE.cg:]FENTRY         the two GLSL stages must link (FILE.cg: another file
//                                         of the same folder; default this file)
//   variant: [-DNAME[=VALUE] ...]         one compile of every entry per line; no variant line
//                                         means one compile without macros
//   expect-fail: REASON                   a known failure: the file must NOT translate
//   expect-fail-target: TARGET REASON     a known failure of one target (glslv:110 ... glslf:300es,
//                                         link:330, spirvv, spirvf, spirv-link); it must still fail
//   error: vertex|fragment ENTRY CODE LINE    the compile must fail with CODE at LINE
//   warning: vertex|fragment ENTRY CODE LINE  the compile must report warning CODE at LINE
//
// Rendered checks (the semantic suite, tests/semantic; any corpus may use them):
//
//   expect: R G B A                       the RGBA cgrender probes (4 numbers)
//   tol: T                                per-channel tolerance (default 1e-4)
//   set: N=v,... [N=v,... ...]            uniform values, each word one cgrender --set
//   texture: NAME=SPEC                    a cgrender --texture (data:FILE relative to the .cg)
//   probe: X,Y                            the probed pixel (default 4,4)
//   render: no|spirv                      compile only / render through cgc's SPIR-V only
//   optimize: yes                         also render each path with cgrender -O (cgc -O3,
//                                         docs/optimization.md)
//   refuse: TARGET CODE                   cgc must reject TARGET (glslf-110, glslv-330,
//                                         glslf-300es, spirvv, spirvf ...) with error CODE
//
// The semantic programs once spelled these `// expect: ...`; they are `//!` lines now, like the
// rest of the grammar (an ordinary comment such as `// a: ...` is never a directive). The
// semantic runner fails a file that still has the old spelling, so none is silently unchecked.
//
// Any other key, or a directive missing its arguments, is a problem (CorpusHeader::problems).
#pragma once

#include "cgc/compiler.h"

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace cgc::test {

using MacroList = std::vector<cgc::MacroDefinition>;

struct ExpectedDiagnostic {
    std::string stage; // "vertex" or "fragment"
    std::string entry, code;
    int line = 0;
    bool isError = true;
};

struct CorpusLink {
    std::string vertexEntry;
    std::string fragmentFile; // empty: the same file
    std::string fragmentEntry;
};

struct CorpusHeader {
    std::string title, bookLines;
    std::vector<std::string> vertexEntries, fragmentEntries;
    std::vector<CorpusLink> links;
    std::vector<MacroList> variants; // as written; see variantsOrDefault
    std::string expectFail;          // non-empty: the whole file is a known failure
    std::map<std::string, std::string> expectFailTargets; // target -> reason
    std::vector<ExpectedDiagnostic> expectedDiagnostics;
    // Rendered checks (see the grammar above).
    std::vector<double> expectRgba;              // empty: no expect line
    double tolerance = 1e-4;                     // tol:
    std::vector<std::string> uniformSets;        // set: words, each "N=v,..."
    std::vector<std::string> textures;           // texture: NAME=SPEC, as written
    std::string probe = "4,4";                   // probe: X,Y
    std::string render;                          // render: "" (both paths), "no", "spirv"
    bool optimize = false;                       // optimize: yes
    std::map<std::string, std::string> refusals; // refuse: target -> code
    std::vector<std::string> problems;           // "line N: what is wrong"

    // The variants to compile: those written, or one without macros.
    std::vector<MacroList> variantsOrDefault() const;
};

enum class HeaderSyntax {
    CgComments, // `//!` lines of a .cg file
    Manifest,   // every line of a .manifest file
};

CorpusHeader parseCorpusHeader(std::string_view text, HeaderSyntax syntax);

// Reads a `.manifest` as a manifest and anything else as a `.cg` file with `//!` lines.
CorpusHeader readCorpusHeader(const std::filesystem::path& path);

// " -DA -DB=2" for messages; " (no -D)" for no macros.
std::string variantLabel(const MacroList& macros);

// The file-name part for a variant: "" for no macros, else the macros joined by '+', each
// NAME or NAME-VALUE with every character of VALUE outside [A-Za-z0-9_] made '_'
// (-DSHADOW_MASK=1 -DCURVATURE -> "SHADOW_MASK-1+CURVATURE").
std::string variantSlug(const MacroList& macros);

} // namespace cgc::test

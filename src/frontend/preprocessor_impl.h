// The Preprocessor class, shared by the preprocessor's files: preprocessor.cpp (file layer,
// output, -E), preprocessor_macros.cpp (expansion), preprocessor_directives.cpp and
// preprocessor_conditionals.cpp. A private header so the layers live in their own files while
// the class's state stays declared in one place; the design note is at the top of preprocessor.cpp.
#pragma once

#include "preprocessor.h"

#include "base/source_file.h"
#include "include_resolver.h"
#include "lexer.h"
#include "pp_expr.h"
#include "pp_lex.h"

#include <algorithm>
#include <bitset>
#include <memory>
#include <unordered_map>
#include <unordered_set>

namespace cgc {
namespace preprocessor_detail {

struct PPTok {
    Token tok;
    bool noExpand = false;    // painted blue: never a macro invocation again
    bool placemarker = false; // an empty argument next to ## (C99 6.10.3.3)
    bool pasteOp = false;     // a ## operator of a macro body, not a ## from an argument
};

struct Macro {
    enum class Builtin { None, Line, File };
    std::string name;
    bool funcLike = false;
    bool variadic = false;
    std::vector<std::string> params;                 // a variadic macro's last one is __VA_ARGS__
    std::unordered_map<std::string, int> paramIndex; // name -> index in params
    std::vector<Token> body;
    SourceLoc loc;
    Builtin builtin = Builtin::None;
    bool disabled = false; // its expansion is being rescanned
};
using MacroPtr = std::shared_ptr<Macro>;

struct Context {
    std::vector<PPTok> toks;
    size_t pos = 0;
    MacroPtr macro;        // re-enabled when the context is popped
    bool isolated = false; // reads as end of input when exhausted
};

struct Cond {
    SourceLoc loc;
    std::string directive;
    bool parentActive = true;
    bool active = false;
    bool taken = false; // some branch was (or must not be) chosen
    bool sawElse = false;
};

struct FileState {
    FileState(uint32_t file, std::shared_ptr<const detail::LogicalSource> text,
              DiagnosticEngine* diags)
        : id(file), src(std::move(text)), lex(src, file, diags) {}
    uint32_t id = 0;
    std::shared_ptr<const detail::LogicalSource> src;
    detail::TokenStream lex; // the file's tokens, read one at a time
    Token cur;               // the current token (EndOfFile at the end)
    std::vector<Cond> conds;
    uint32_t mapFile = 0; // #line: file id reported instead of id (0: none)
    int64_t lineDelta = 0;
    bool lineDirectivesScanned = false;
    std::vector<uint32_t> lineDirectiveLines; // physical lines holding #line, sorted
};

constexpr uint64_t kMaxLinePad = 1u << 20;      // blank lines a #line copy may start with
constexpr size_t kMaxLineCopyBytes = 32u << 20; // all #line copies together
constexpr uint64_t kMaxLineNumber = 2147483647; // C99 6.10.4p3
// Room the output starts with: more than a book shader's tokens, so that the vector does not
// move its tokens (each a std::string) again and again while a small shader grows it.
constexpr size_t kOutputTokensReserved = 1024;

std::string quoteString(const std::string& s);
std::string unquoteString(const std::string& lit);
bool isCompleteString(const Token& t);
std::string joinTokens(const std::vector<Token>& toks, size_t from = 0);
bool isAllDigits(const std::string& s);

class Preprocessor {
public:
    Preprocessor(SourceManager& sm, const PreprocessorOptions& opts, DiagnosticEngine& diags)
        : sm_(sm), opts_(opts), diags_(diags), includes_(sm, opts.includeDirs) {}

    PreprocessResult run(uint32_t mainFile);

private:
    // ---- diagnostics
    [[gnu::cold]] void diagAt(Severity sev, const char* code, const Token& at,
                              const std::string& msg) {
        if (at.loc.valid())
            diags_.report(sev, code, at.loc, msg, at.expansion);
        else
            diags_.report(sev, code, at.expansion, msg);
    }
    [[gnu::cold]] void error(const char* code, const Token& at, const std::string& msg) {
        diagAt(Severity::Error, code, at, msg);
    }
    [[gnu::cold]] void errorStop(const char* code, const Token& at, const std::string& msg) {
        if (stopped_) return;
        error(code, at, msg);
        stopped_ = true;
    }
    static SourceLoc outerLoc(const Token& t) { return t.expansion.valid() ? t.expansion : t.loc; }

    // ---- file layer
    bool pushFile(uint32_t id, const Token* includedAt);
    static void advance(FileState& f) { f.lex.next(f.cur); }
    void finishFile();
    Token mapped(const FileState& f, Token raw) const; // raw with #line applied
    static void mapInPlace(const FileState& f, Token& t);
    bool isPlainSourceToken(const FileState& f) const;
    static bool isActive(const FileState& f) { return f.conds.empty() || f.conds.back().active; }
    Token lexNext();

    // ---- expansion layer
    PPTok nextRaw();
    PPTok nextExpanded();
    bool pushContext(Context c, const Token& at);
    void popContext();
    void pushBack(PPTok t);
    bool charge(size_t n, const Token& at);
    void expandObject(const PPTok& name, const MacroPtr& m);
    std::optional<std::vector<std::vector<PPTok>>> collectArgs(const PPTok& name, const Macro& m);
    void expandFunction(const PPTok& name, const MacroPtr& m,
                        const std::vector<std::vector<PPTok>>& args);
    std::vector<PPTok> paste(std::vector<PPTok> in, SourceLoc outer);
    Token stringize(const std::vector<PPTok>& arg, const Token& hash, SourceLoc outer) const;
    PPTok builtinToken(const PPTok& t, const Macro& m) const;
    std::vector<PPTok> expandIsolated(std::vector<PPTok> toks, const Token& at);
    std::vector<Token> expandLine(const std::vector<Token>& toks, const Token& at);
    bool isDefined(const std::string& name) const { return macros_.count(name) != 0; }
    // Every identifier of the input is looked up as a macro name; most start with a letter no
    // macro name starts with, and this filter answers for them without hashing the name.
    // Conservative: #undef leaves the letter set.
    void defineMacro(MacroPtr m) {
        macroInitials_[static_cast<unsigned char>(m->name.empty() ? 0 : m->name[0])] = true;
        std::string name = m->name;
        macros_[std::move(name)] = std::move(m);
    }
    bool mayBeMacro(const std::string& name) const {
        return !name.empty() && macroInitials_[static_cast<unsigned char>(name[0])];
    }

    // ---- directives
    void directive();
    void conditional(const std::string& name, const Token& hash, const std::vector<Token>& rest);
    bool evalIf(const std::vector<Token>& rest, const Token& hash);
    void extraTokens(const std::vector<Token>& rest, size_t from, const std::string& directive);
    bool checkMacroName(const Token& name, bool define);
    void doDefine(const std::vector<Token>& rest, const Token& dirTok);
    bool parseParams(const std::vector<Token>& rest, size_t& i, Macro& m, const Token& nameTok);
    void doUndef(const std::vector<Token>& rest, const Token& dirTok);
    void doInclude(const std::vector<Token>& rest, const Token& hash);
    void doLine(const std::vector<Token>& rest, const Token& hash, uint32_t lastRawLine, bool gnu);
    void applyLine(uint64_t line, const std::optional<std::string>& file, uint32_t lastRawLine);
    void doPragma(const std::vector<Token>& rest, const Token& hash);
    void pragmaOperator(const PPTok& t);

    // ---- output
    void drain();
    void emit(PPTok t);
    void defineBuiltins();

    SourceManager& sm_;
    const PreprocessorOptions& opts_;
    DiagnosticEngine& diags_;

    std::unordered_map<std::string, MacroPtr> macros_;
    std::bitset<256> macroInitials_; // first bytes of the names in macros_ (mayBeMacro)
    std::vector<FileState> files_;
    std::vector<Context> ctx_;
    IncludeResolver includes_;
    // Logical text per file id, shared by every inclusion of the file.
    std::unordered_map<uint32_t, std::shared_ptr<const detail::LogicalSource>> logical_;
    size_t sourceBytes_ = 0;     // text of distinct files read, against maxTotalSourceBytes
    size_t macroBodyTokens_ = 0; // tokens held by macro definitions, against maxOutputTokens
    std::unordered_set<uint32_t> onceFiles_;
    std::vector<Token> out_;
    std::vector<Pragma> pragmas_;
    Token lastEof_;
    size_t work_ = 0;
    size_t lineCopyBytes_ = 0;
    bool stopped_ = false;
};

} // namespace preprocessor_detail
} // namespace cgc

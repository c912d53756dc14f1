// Private to sema: the checker class shared by sema.cpp (declarations, statements,
// entry rules) and sema_expr.cpp (expressions, conversions, overloads).
#pragma once

#include "sema.h"
#include "type_limits.h"

#include "ir/builtins.h"

#include <map>
#include <optional>
#include <unordered_map>

namespace cgc {

// Ranks of Cg's usual arithmetic conversions (Appendix A, Type-Promotion Rules);
// untyped constants (`2`, `1.5`) rank below typed values so they do not promote.
// Spec (Cg_language.txt, Expressions): an int with an unsigned int of its size converts to
// unsigned; integers with floats to the float type.
enum class ArithRank { Bool, CInt, Int, UInt, CFloat, Fixed, Half, Float };

// The untyped `sampler` (spec: usable wherever a specific sampler type is).
inline bool isGenericSampler(const ir::Type* t) {
    return t && t->isSampler() && t->samplerDim() == ir::SamplerDim::Generic;
}

// How an argument converts to a parameter type, best first.
enum class ConversionRank { Exact, Promotion, Implicit, None };

class Checker {
public:
    Checker(ast::TranslationUnit& tu, const Profile& profile, const SemaOptions& options,
            ir::TypeTable& types, DiagnosticEngine& diags)
        : tu_(tu), profile_(profile), options_(options), types_(types), diags_(diags) {}

    SemaResult run();

    // ---- sema.cpp
    void declareGlobal(ast::TopLevel& top);
    void checkFunctionBody(ast::FunctionDecl* f);
    void checkTechniques();
    void checkStmt(ast::Stmt* s);
    void checkLocalDecl(ast::DeclStmt* d);
    void checkVarDecl(ast::VarDecl* v);
    const ir::Type* resolveType(ast::TypeSpec& spec);
    const ir::Type* resolveStruct(ast::StructDecl* s);
    // `packed`: the declaration's arrays are packed (vectors and matrices, C1064).
    const ir::Type* applyArrayDims(const ir::Type* base, std::vector<ast::Expr*>& dims,
                                   SourceLoc loc, bool allowUnsized, bool packed = false);
    const ir::Type* packedArray(const ir::Type* element, int length, int innerLength,
                                SourceLoc loc);
    std::optional<long long> evalConstInt(ast::Expr* e);
    struct IntConstant {
        double value; // canonical in kind (ir/constant_fold.h)
        ir::ScalarKind kind;
    };
    std::optional<IntConstant> evalIntConstant(ast::Expr* e);
    std::optional<IntConstant> constantOfVar(const ast::VarDecl* var);
    std::unordered_map<const ast::VarDecl*, std::optional<IntConstant>> constInts_; // memo
    int constEvalDepth_ = 0;
    // Interface-typed locals and entry parameters (C1072): the implementation an expression
    // of interface type holds, recorded on a local when it is initialised or assigned.
    bool interfaceImpl(ast::Expr* value, const ir::Type*& type, const ast::VarDecl*& param);
    void bindInterfaceLocal(ast::VarDecl* v, ast::Expr* value, SourceLoc loc);
    void requireImplementation(ast::Expr* e);
    void resolveEntryInterfaces(ast::FunctionDecl* entry);
    void checkEntrySemantics(ast::FunctionDecl* entry);
    void computeReachable(SemaResult& out);
    void checkUniformLimits(const SemaResult& out);

    // ---- sema_whole_file.cpp: profiles before functions, constructs of other stages, and
    // diagnostics of functions the entry does not reach
    int profileMatch(const ast::FunctionDecl* f) const;
    void declareProfiledFunction(ast::FunctionDecl* f);
    const ir::Type* resolveTemplateType(ast::TypeSpec& spec);
    [[gnu::cold]] void noteStageOnly(SourceLoc loc, const char* code, std::string message);
    bool checkStageOnlyCall(ast::CallExpr* e, const ir::Type*& result);
    void reportStageOnlyUses(ast::FunctionDecl* f);
    bool checkEntryStage(ast::FunctionDecl* entry);
    [[gnu::cold]] void reportEntryNotAvailable();
    void warnPrecise(const ast::Qualifiers& q);

    // ---- geometry_entry.cpp: geometry programs (glslg, spirvg; docs/geometry.md)
    void prepareGeometry();
    bool checkGeometryEntry(ast::FunctionDecl* entry);
    void checkGeometryEntrySemantics(ast::FunctionDecl* entry);
    bool checkGeometryCall(ast::CallExpr* e, const ir::Type*& result);
    std::optional<long long> countEmittedVertices(const ast::Stmt* s, int depth);
    bool geometry() const { return profile_.stage == TargetStage::Geometry; }
    std::string stageWord() const;
    int geometryVertices_ = 3; // the entry's vertices per input primitive (AttribArray length)
    ir::GeometryLayout geometryLayout_;
    // emitVertex outputs given an interpolation modifier (`c : COLOR0.FLAT`): the first
    // modifier of each output semantic and where it was written (C1308 when another differs).
    std::map<std::string, std::pair<std::string, SourceLoc>> geometryOutputModifiers_;
    void checkEmitVertexModifier(const std::string& semantic, const std::string& c,
                                 const ir::Type* type, SourceLoc loc);
    // ---- tessellation_entry.cpp: tessellation programs (docs/tessellation.md)
    bool tessellation() const {
        return profile_.stage == TargetStage::TessControl ||
               profile_.stage == TargetStage::TessEval;
    }
    std::string tessellationStageWords() const;
    bool checkTessellationEntry(ast::FunctionDecl* entry);
    void checkTessellationEntrySemantics(ast::FunctionDecl* entry);
    bool reportTessellationSemantics(ast::FunctionDecl* entry);
    ir::TessellationLayout tessellationLayout_;
    void keepReachedStructs(SemaResult& out);
    void replayDiagnostics(DiagnosticEngine& out, const SemaResult& result) const;
    // Diagnostics are collected first and then replayed (replayDiagnostics): those reported
    // while a function's signature or body is checked belong to it, so that errors in a
    // function the entry never reaches become one warning (C1080).
    void setDiagOwner(ast::FunctionDecl* f) {
        diagOwner_ = f;
        ownerMarks_.push_back({diags_.all().size(), f});
    }
    struct DiagOwnerScope {
        Checker& c;
        ast::FunctionDecl* saved;
        DiagOwnerScope(Checker& checker, ast::FunctionDecl* f)
            : c(checker), saved(checker.diagOwner_) {
            c.setDiagOwner(f);
        }
        ~DiagOwnerScope() { c.setDiagOwner(saved); }
        DiagOwnerScope(const DiagOwnerScope&) = delete;
        DiagOwnerScope& operator=(const DiagOwnerScope&) = delete;
    };
    ast::FunctionDecl* diagOwner_ = nullptr;
    std::vector<std::pair<size_t, ast::FunctionDecl*>> ownerMarks_;
    struct StageOnlyUse {
        SourceLoc loc;
        const char* code;
        std::string message;
    };
    std::map<ast::FunctionDecl*, std::vector<StageOnlyUse>> stageOnlyUses_;
    // Functions declared for other profiles only (never checked), by name.
    std::map<std::string, std::vector<ast::FunctionDecl*>> otherProfileFunctions_;
    std::map<const ast::StructDecl*, ast::FunctionDecl*> structOwner_;

    // ---- sema_expr.cpp
    const ir::Type* checkExpr(ast::Expr*& e);
    const ir::Type* checkExprInner(ast::Expr*& e);
    const ir::Type* checkName(ast::NameExpr* e);
    const ir::Type* checkMember(ast::MemberExpr* e);
    const ir::Type* checkIndex(ast::IndexExpr* e);
    const ir::Type* checkCall(ast::CallExpr* e);
    const ir::Type* resolveUserCall(ast::CallExpr* e, std::vector<ast::FunctionDecl*> candidates,
                                    const std::vector<const ir::Type*>& argTypes);
    void declareFunctionSignature(ast::FunctionDecl* f);
    const ir::Type* checkCallOrAlias(ast::Expr*& e);
    const ir::Type* checkBuiltinCall(ast::CallExpr* e, const ir::BuiltinInfo& info);
    // ---- diagnostic_notes.cpp: notes after an error, "did you mean" and the candidates
    [[gnu::cold]] void noteSimilarVariable(const std::string& name, SourceLoc loc);
    [[gnu::cold]] void noteSimilarFunction(const std::string& name, SourceLoc loc);
    [[gnu::cold]] void noteSimilarType(const std::string& name, SourceLoc loc);
    [[gnu::cold]] void noteSimilarMember(const ir::Type* structType, const std::string& name,
                                         SourceLoc loc);
    [[gnu::cold]] void noteSimilarMethod(const ast::StructDecl* s, const std::string& name,
                                         SourceLoc loc);
    [[gnu::cold]] void noteUserCandidates(const std::vector<ast::FunctionDecl*>& candidates);
    [[gnu::cold]] void noteLibraryCandidates(const ir::BuiltinInfo& info, SourceLoc loc);
    std::string functionSignature(const ast::FunctionDecl* f) const;
    // C1041: the entry is not there; what the file does define.
    [[gnu::cold]] void noteDefinedFunctions();
    // Edit-distance work left for hints in this compile (did_you_mean.h): about 50 ms.
    size_t hintBudget_ = size_t{64} << 20;
    // ---- compat_checks.cpp (docs/compatibility.md)
    // A call of `fract`, `mix` or `mod` the program does not declare: the library function
    // the GLSL name means (warning C7501-C7503); null for any other call.
    const ir::BuiltinInfo* glslSpelledBuiltin(ast::CallExpr* e);
    // An interpolation modifier (`TEXCOORD0.FLAT`) where there is nothing to interpolate
    // (warning C1202): `c` is the canonical semantic of a binding.
    void checkInterpolationModifier(const std::string& semantic, const std::string& c, bool output,
                                    SourceLoc loc);
    // -strict (SemaOptions::questionableWarnings): an assignment used as a condition (C7531).
    void warnAssignmentAsCondition(const ast::Expr* cond);
    // -strict: an implicit float-to-integer conversion of a typed value (C7530).
    void warnFloatToIntTruncation(const ast::Expr* e, const ir::Type* from, const ir::Type* to);
    const ir::Type* checkConstruct(ast::ConstructExpr* e);
    const ir::Type* checkCast(ast::CastExpr* e);
    const ir::Type* checkUnary(ast::UnaryExpr* e);
    const ir::Type* checkBinary(ast::BinaryExpr* e);
    const ir::Type* checkAssign(ast::AssignExpr* e);
    const ir::Type* checkConditional(ast::ConditionalExpr* e);
    // ---- initializers.cpp
    void checkInitializer(ast::Expr*& init, const ir::Type* target, SourceLoc loc);
    // C-style brace elision: `float3 a[2] = {1, 2, 3, 4, 5, 6}` regrouped as {{1,2,3},{4,5,6}}.
    bool elideBraces(ast::InitListExpr* list, const ir::Type* target);
    ast::Expr* takeInitializer(std::vector<ast::Expr*>& flat, size_t& pos, const ir::Type* t,
                               bool& ok);
    // ---- uniform_writes.cpp
    // `g = s;` for a global sampler g: recorded while bodies are checked, resolved once the
    // entry is known (C7205, or C1028 where it cannot be resolved statically).
    bool recordSamplerGlobalAssign(ast::AssignExpr* e);
    void resolveSamplerGlobals(SemaResult& out);
    struct SamplerGlobalAssign {
        ast::AssignExpr* assign;
        ast::FunctionDecl* function;
    };
    std::vector<SamplerGlobalAssign> samplerGlobalAssigns_;
    std::set<const ast::Expr*> topLevelExprs_; // expression statements of function bodies
    // A generic `sampler` global or entry parameter passed to a lookup takes its type.
    void inferGenericSampler(ast::Expr* arg, const ir::Type* concrete);
    std::map<const ast::VarDecl*, SourceLoc> inferredSamplers_;
    // Unsized global uniform arrays: the largest constant index used, and a use with a
    // non-constant index (invalid loc if none).
    struct UnsizedUniformUses {
        long long maxIndex = -1;
        SourceLoc dynamicIndex;
    };
    std::map<ast::VarDecl*, UnsizedUniformUses> unsizedUniforms_;
    void recordUnsizedUniformIndex(ast::IndexExpr* e);
    void sizeUnsizedUniforms();
    // ---- vertex_bias.cpp: tex2Dbias & co in a vertex program read as tex2Dlod (C7207)
    const ir::BuiltinInfo* vertexBiasAsLod(ast::CallExpr* e, const ir::BuiltinInfo& info);
    // ---- constructors.cpp (forms NVIDIA's cgc accepted beyond the spec)
    const ir::Type* checkConstructOrConversion(ast::Expr*& e);
    const ir::Type* checkCastOrStructCast(ast::Expr*& e);
    ast::Expr* scalarFill(ast::Expr* value, const ir::Type* t, const ir::Type* whole,
                          SourceLoc loc);
    const ir::Type* truncatedShape(const ir::Type* a, const ir::Type* b, ir::ScalarKind k);
    // Makes `e` have type `to`, inserting an ImplicitConversionExpr; reports an error
    // (code) or truncation warning as Cg's Table 9 says. Returns false on error.
    bool convertTo(ast::Expr*& e, const ir::Type* to, const char* errorCode,
                   const std::string& what);
    ConversionRank conversionRank(const ir::Type* from, const ir::Type* to, bool fromLiteral);
    bool isUntypedConstant(const ast::Expr* e) const;
    ArithRank arithRank(const ast::Expr* e) const;
    ir::ScalarKind commonKind(const ast::Expr* a, const ast::Expr* b) const;
    // Shape of a binary operation on a and b (scalar smearing); null if incompatible.
    const ir::Type* binaryShape(const ir::Type* a, const ir::Type* b, ir::ScalarKind k);
    void requireLValue(ast::Expr* target, SourceLoc loc);
    std::string typeName(const ir::Type* t) const { return t ? t->str() : "<error>"; }

    // ---- scopes
    struct Symbol {
        ast::VarDecl* var = nullptr;
        std::vector<ast::FunctionDecl*> functions;
        const ir::Type* type = nullptr; // typedef / struct name
    };
    void pushScope() { scopes_.emplace_back(); }
    void popScope() { scopes_.pop_back(); }
    Symbol* lookup(const std::string& name);
    void declareVar(ast::VarDecl* v);

    ast::TranslationUnit& tu_;
    const Profile& profile_;
    const SemaOptions& options_;
    ir::TypeTable& types_;
    DiagnosticEngine& diags_;
    TypeLimitChecker limits_{diags_};

    std::vector<std::unordered_map<std::string, Symbol>> scopes_;
    std::map<const ast::StructDecl*, ir::Type*> structTypes_;
    std::map<const ir::Type*, ast::StructDecl*> structDecls_;
    // Whether t is an interface type, and whether struct type s implements interface type i.
    bool isInterfaceType(const ir::Type* t) const;
    bool implementsInterface(const ir::Type* s, const ir::Type* i) const;
    // Checks that s defines every member function of its interface (C1071).
    void checkImplementation(ast::StructDecl* s);
    std::vector<ast::StructDecl*> structs_;
    std::vector<ast::FunctionDecl*> functions_; // definitions, in source order
    std::vector<ast::VarDecl*> globals_;

    // Per function being checked.
    ast::FunctionDecl* currentFunction_ = nullptr;
    int loopDepth_ = 0;
    bool sawReturnValue_ = false;
    std::map<ast::FunctionDecl*, std::set<ast::FunctionDecl*>> calls_;
    std::map<ast::FunctionDecl*, std::set<ast::VarDecl*>> globalUses_;
    std::map<ast::FunctionDecl*, std::vector<std::pair<ir::BuiltinFn, SourceLoc>>> builtinUses_;
    std::map<ast::FunctionDecl*, std::vector<SourceLoc>> discardUses_;
    // A global's initializer runs before the entry (lowering stores it at the top of main), so
    // what it reads and calls is used whenever the global is.
    ast::VarDecl* currentGlobal_ = nullptr;
    std::map<ast::VarDecl*, std::set<ast::VarDecl*>> initGlobalUses_;
    std::map<ast::VarDecl*, std::set<ast::FunctionDecl*>> initCalls_;
    std::set<const ast::VarDecl*> assigned_;
    // Expression depth: the parser bounds nesting, but left-associative chains such as
    // `1 + 1 + ... + 1` are built without recursion and can still be arbitrarily deep.
    int exprDepth_ = 0;
    bool exprDepthReported_ = false;
    static constexpr int kMaxExprDepth = 1000;
};

} // namespace cgc

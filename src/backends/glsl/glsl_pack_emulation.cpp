// pack_* / unpack_* emulations (see glsl_pack_emulation.h for why and how exact).
#include "glsl_pack_emulation.h"

namespace cgc::glsl {

using ir::BuiltinFn;

namespace {

bool isPackFn(BuiltinFn fn) {
    switch (fn) {
    case BuiltinFn::Pack2Half:
    case BuiltinFn::Unpack2Half:
    case BuiltinFn::Pack2Ushort:
    case BuiltinFn::Unpack2Ushort:
    case BuiltinFn::Pack4Byte:
    case BuiltinFn::Unpack4Byte:
    case BuiltinFn::Pack4Ubyte:
    case BuiltinFn::Unpack4Ubyte:
        return true;
    default:
        return false;
    }
}

bool isHalfFn(BuiltinFn fn) {
    return fn == BuiltinFn::Pack2Half || fn == BuiltinFn::Unpack2Half;
}

#define CG_PACK_INT(name, ...) const char* const name = #__VA_ARGS__;
#define CG_PACK_FLOAT(name, ...) const char* const name = #__VA_ARGS__;
#include "glsl_pack_helpers.inc"
#undef CG_PACK_INT
#undef CG_PACK_FLOAT

// The helpers are stringified macro arguments, one line each: back to one statement a line,
// indented by braces (a `;` inside parentheses, as in `for (...)`, stays on its line).
std::string formatted(const char* text) {
    std::string out;
    int depth = 0, parens = 0;
    bool lineStart = true;
    auto newline = [&]() {
        while (!out.empty() && out.back() == ' ') out.pop_back();
        out += '\n';
        lineStart = true;
    };
    for (const char* c = text; *c; ++c) {
        if (lineStart) {
            if (*c == ' ') continue;
            if (*c == '}') --depth;
            out.append(size_t(depth) * 4, ' ');
            lineStart = false;
            if (*c == '}') {
                out += '}';
                if (c[1] == ' ' && c[2] == 'e') { // `} else {`
                    continue;
                }
                newline();
                continue;
            }
        }
        out += *c;
        if (*c == '(') ++parens;
        if (*c == ')') --parens;
        if (*c == '{') {
            ++depth;
            newline();
        } else if (*c == ';' && parens == 0) {
            newline();
        } else if (c[1] == '}' && *c == ' ') {
            out.pop_back();
            newline();
        }
    }
    return out;
}

void add(EmitContext& ctx, const std::string& key, const char* text) {
    if (!ctx.helpers.has(key)) ctx.helpers.add(key, formatted(text));
}

void addFloatBase(EmitContext& ctx) {
    add(ctx, "cg_round_even", kRoundEven);
    add(ctx, "cg_pow2", kPow2);
    add(ctx, "cg_float_from_bits", kFloatFromBits);
    add(ctx, "cg_bits_of_float", kBitsOfFloat);
}

} // namespace

std::string requirePackEmulation(EmitContext& ctx, BuiltinFn fn) {
    const Target& t = ctx.target;
    if (t.esAtLeast(300) || t.desktopAtLeast(420)) return "";
    if (t.bitsToFloat()) {
        // The other pack functions: BuiltinPolyfill's helpers (ir/passes/builtin_polyfill.h).
        if (fn == BuiltinFn::Pack2Half) {
            add(ctx, "cg_half_bits", kHalfBitsInt);
            add(ctx, "cg_pack_2half", kPack2HalfInt);
            return "cg_pack_2half";
        }
        if (fn == BuiltinFn::Unpack2Half) {
            add(ctx, "cg_half_value", kHalfValueInt);
            add(ctx, "cg_unpack_2half", kUnpack2HalfInt);
            return "cg_unpack_2half";
        }
        return "";
    }
    struct Helper {
        BuiltinFn fn;
        const char* name;
        const char* text;
    };
    static const Helper helpers[] = {
        {BuiltinFn::Pack2Half, "cg_pack_2half", kPack2HalfFloat},
        {BuiltinFn::Unpack2Half, "cg_unpack_2half", kUnpack2HalfFloat},
        {BuiltinFn::Pack2Ushort, "cg_pack_2ushort", kPack2UshortFloat},
        {BuiltinFn::Unpack2Ushort, "cg_unpack_2ushort", kUnpack2UshortFloat},
        {BuiltinFn::Pack4Byte, "cg_pack_4byte", kPack4ByteFloat},
        {BuiltinFn::Unpack4Byte, "cg_unpack_4byte", kUnpack4ByteFloat},
        {BuiltinFn::Pack4Ubyte, "cg_pack_4ubyte", kPack4UbyteFloat},
        {BuiltinFn::Unpack4Ubyte, "cg_unpack_4ubyte", kUnpack4UbyteFloat},
    };
    for (const Helper& h : helpers) {
        if (h.fn != fn) continue;
        addFloatBase(ctx);
        if (isHalfFn(fn)) {
            add(ctx, "cg_half_bits", kHalfBitsFloat);
            add(ctx, "cg_half_value", kHalfValueFloat);
        }
        add(ctx, h.name, h.text);
        return h.name;
    }
    return "";
}

std::string packEmulationWarning(const Target& t, BuiltinFn fn) {
    if (!isPackFn(fn) || t.bitsToFloat()) return "";
    std::string name = ir::builtinInfo(fn).name;
    bool pack = name.rfind("pack", 0) == 0;
    return "\"" + name +
           "\" before GLSL 3.30 / ES 3.00 (no floatBitsToUint / uintBitsToFloat) is emulated "
           "with float arithmetic: exact where the " +
           (pack ? "packed" : "unpacked") +
           " 32-bit pattern is a normal float; one whose float exponent bits are all zero (a "
           "denormal float, e.g. " +
           (isHalfFn(fn) ? "a y below 2^-15 in magnitude" : "a top byte of 0 or 128") +
           ") is exact only where the driver keeps denormals, and one whose exponent bits are "
           "all one is an infinity or a NaN without its payload (compile for GLSL 3.30 or "
           "later for exact bits)";
}

} // namespace cgc::glsl

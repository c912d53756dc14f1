// The stdlib conformance table, part two: matrices, the integer overloads, bits and bit casts,
// pack / unpack, and inverse. The model and the entry makers are in stdlib_conformance.h.
#include "stdlib_conformance.h"

namespace stdlib_conformance {

void addMatrixIntegerAndBitFunctions(std::vector<Fn>& fns) {
    auto add1 = adder1(fns);
    auto add2 = adder2(fns);
    auto add3 = adder3(fns);
    auto addVec = adderVec(fns);

    // ---------------- matrices (rows a, b, c, d: Cg's float4x4(a, b, c, d))
    auto m = [](const In& in, int r, int c) { return in[size_t(r * 4 + c)]; };
    addVec(
        "determinant(float2x2)", "r.x = determinant(float2x2(a.x, a.y, a.z, a.w));", 1, 2, 0,
        [](const In& in, Out& o) {
            double p = in[0] * in[3], q = in[1] * in[2];
            o[0].value(p - q).withScale(std::max(std::fabs(p), std::fabs(q)));
        },
        vecCases(128, 10));
    auto det = [m](const In& in, int n, double& scale) {
        // Laplace expansion in double, and the largest product magnitude as the scale.
        std::function<double(std::vector<int>, std::vector<int>, double&)> rec;
        rec = [&](std::vector<int> rows, std::vector<int> cols, double& sc) -> double {
            if (rows.size() == 1) {
                sc = std::fabs(m(in, rows[0], cols[0]));
                return m(in, rows[0], cols[0]);
            }
            double s = 0;
            sc = 0;
            for (size_t j = 0; j < cols.size(); ++j) {
                std::vector<int> r2(rows.begin() + 1, rows.end()), c2 = cols;
                c2.erase(c2.begin() + long(j));
                double subScale = 0;
                double minor = rec(r2, c2, subScale);
                double a = m(in, rows[0], cols[j]);
                s += (j % 2 ? -1 : 1) * a * minor;
                sc = std::max(sc, std::fabs(a) * subScale);
            }
            return s;
        };
        std::vector<int> idx;
        for (int i = 0; i < n; ++i) idx.push_back(i);
        return rec(idx, idx, scale);
    };
    addVec(
        "determinant(float3x3)",
        "r.x = determinant(float3x3(a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z));", 1, 8, 0,
        [det](const In& in, Out& o) {
            double sc = 0;
            double d = det(in, 3, sc);
            o[0].value(d).withScale(sc);
        },
        vecCases(128, 10));
    addVec(
        "determinant(float4x4)", "r.x = determinant(float4x4(a, b, c, d));", 1, 16, 0,
        [det](const In& in, Out& o) {
            double sc = 0;
            double d = det(in, 4, sc);
            o[0].value(d).withScale(sc);
        },
        vecCases(128, 10));
    addVec(
        "transpose(float4x4)", "float4x4 t = transpose(float4x4(a, b, c, d)); r = t[1] + t[2] * 0;",
        4, 0, 0,
        [](const In& in, Out& o) {
            for (int k = 0; k < 4; ++k) o[size_t(k)].value(in[size_t(k * 4 + 1)]);
        },
        vecCases(32, 10));
    addVec(
        "transpose(float2x3)",
        "float3x2 t = transpose(float2x3(a.xyz, b.xyz)); r = float4(t[0], t[2]);", 4, 0, 0,
        [](const In& in, Out& o) {
            o[0].value(in[0]);
            o[1].value(in[4]);
            o[2].value(in[2]);
            o[3].value(in[6]);
        },
        vecCases(32, 10));
    auto mulRef = [](const In& in, int rows, int cols, bool vecFirst, int vecBase, Out& o) {
        // mul(M, v): r_i = sum_j M[i][j] v_j; mul(v, M): r_j = sum_i v_i M[i][j].
        const int n = vecFirst ? cols : rows;
        for (int i = 0; i < n; ++i) {
            double s = 0, sa = 0;
            const int k = vecFirst ? rows : cols;
            for (int j = 0; j < k; ++j) {
                double mv = vecFirst ? in[size_t(j * 4 + i)] : in[size_t(i * 4 + j)];
                double p = mv * in[size_t(vecBase + j)];
                s += p;
                sa += std::fabs(p);
            }
            o[size_t(i)].value(s).withScale(sa);
        }
    };
    addVec(
        "mul(float4x4, float4)", "r = mul(float4x4(a, b, c, d), a);", 4, 4, 0,
        [mulRef](const In& in, Out& o) { mulRef(in, 4, 4, false, 0, o); }, vecCases(64, 10));
    addVec(
        "mul(float4, float4x4)", "r = mul(b, float4x4(a, b, c, d));", 4, 4, 0,
        [mulRef](const In& in, Out& o) { mulRef(in, 4, 4, true, 4, o); }, vecCases(64, 10));
    addVec(
        "mul(float3x3, float3)", "r.xyz = mul(float3x3(a.xyz, b.xyz, c.xyz), d.xyz);", 3, 4, 0,
        [mulRef](const In& in, Out& o) { mulRef(in, 3, 3, false, 12, o); }, vecCases(64, 10));
    addVec(
        "mul(float2x3, float3)", "r.xy = mul(float2x3(a.xyz, b.xyz), d.xyz);", 2, 4, 0,
        [mulRef](const In& in, Out& o) { mulRef(in, 2, 3, false, 12, o); }, vecCases(64, 10));
    addVec(
        "mul(float2x2, float2x2)",
        "float2x2 p = mul(float2x2(a.xy, a.zw), float2x2(b.xy, b.zw)); r = float4(p[0], p[1]);", 4,
        4, 0,
        [](const In& in, Out& o) {
            // A = [a.x a.y; a.z a.w], B = [b.x b.y; b.z b.w]
            for (int i = 0; i < 2; ++i)
                for (int j = 0; j < 2; ++j) {
                    double p = in[size_t(i * 2)] * in[size_t(4 + j)];
                    double q = in[size_t(i * 2 + 1)] * in[size_t(4 + 2 + j)];
                    o[size_t(i * 2 + j)].value(p + q).withScale(std::fabs(p) + std::fabs(q));
                }
        },
        vecCases(64, 10));

    const size_t firstIntegerFn = fns.size();
    // ---------------- integer overloads (abs.txt, min.txt, max.txt, clamp.txt, sign.txt,
    // dot.txt on int): integer-valued inputs (exact in float), results exact.
    const std::vector<float> ints = [] {
        std::vector<float> v = {0,
                                1,
                                -1,
                                2,
                                -2,
                                7,
                                -7,
                                100,
                                -100,
                                65535,
                                -65536,
                                16777216,
                                -16777216,
                                1073741824.0f,
                                -1073741824.0f,
                                2147483520.0f};
        for (int i = 0; i < 64; ++i) v.push_back(float(int(rng()() % 2001) - 1000));
        for (int i = 0; i < 32; ++i) v.push_back(float(int32_t(rng()()) >> 8));
        return v;
    }();
    auto iadd1 = [&](const std::string& name, const std::string& call, Scalar1 f) {
        add1(name, "r = (float4)" + call + ";", 0, 0, f, ints);
        fns.back().cg = "int4 i = (int4)a; r = (float4)" + call + ";";
    };
    iadd1("abs(int)", "abs(i)", [](double x, Expected& e) { e.value(std::fabs(x)); });
    iadd1("sign(int)", "sign(i)",
          [](double x, Expected& e) { e.value(double(x > 0) - double(x < 0)); });
    add2(
        "min(int)", "", 0, 0, [](double a, double b, Expected& e) { e.value(a < b ? a : b); }, ints,
        ints);
    fns.back().cg = "r = (float4)min((int4)a, (int4)b);";
    add2(
        "max(int)", "", 0, 0, [](double a, double b, Expected& e) { e.value(a > b ? a : b); }, ints,
        ints);
    fns.back().cg = "r = (float4)max((int4)a, (int4)b);";
    add3(
        "clamp(int)", "", 0, 0,
        [](double x, double lo, double hi, Expected& e) {
            double m = hi < x ? hi : x;
            e.value(lo > m ? lo : m);
            // Known deviation (as clamp on float): GLSL/SPIR-V give hi when lo > hi.
            if (lo > hi) e.deviation(std::min(std::max(x, lo), hi));
        },
        ints, ints, ints);
    fns.back().cg = "r = (float4)clamp((int4)a, (int4)b, (int4)c);";
    {
        // dot(int4, int4) and dot(int2, int2): |terms| <= 2^11, so every sum is exact in float.
        std::vector<In> cases = randomCases(96, [] { return std::round(unitRand() * 2048); });
        addVec(
            "dot(int4)", "r.x = dot((int4)a, (int4)b); r.y = dot((int2)c.xy, (int2)d.xy);", 2, 0, 0,
            [](const In& in, Out& o) {
                double s = 0;
                for (int k = 0; k < 4; ++k) s += in[size_t(k)] * in[size_t(4 + k)];
                o[0].value(s);
                o[1].value(in[8] * in[12] + in[9] * in[13]);
            },
            cases);
    }

    // ---------------- bits (bitCount.txt ... findMSB.txt, gpu_shader5 bit fields), bit casts
    // 32-bit patterns travel as two 16-bit halves: an input x = (int(hi) << 16) | int(lo)
    // from (a.x, a.y) (second lane: a.z, a.w), an output v as (v >> 16, v & 0xffff) in
    // (r.x, r.y) (second: r.z, r.w). Every result is exact.
    const std::string cgBits = "int x0 = ((int)a.x << 16) | (int)a.y; int x1 = ((int)a.z << 16) | "
                               "(int)a.w; ";
    const std::string cgOut = " r = float4(v0 >> 16, v0 & 0xffff, v1 >> 16, v1 & 0xffff);";
    auto halves = [](uint32_t v, Out& o, size_t lane) {
        o[lane * 2].value(double(int32_t(v) >> 16));
        o[lane * 2 + 1].value(double(v & 0xffffu));
    };
    auto bitsOf = [](const In& in, size_t lane) {
        return (uint32_t(int32_t(in[lane * 2])) << 16) | uint32_t(int32_t(in[lane * 2 + 1]));
    };
    std::vector<uint32_t> patterns = {
        0u,          1u,          2u,          3u,          0x80000000u, 0x7fffffffu,
        0xffffffffu, 0xfffffffeu, 0x00010000u, 0x0000ffffu, 0x12345678u, 0xdeadbeefu,
        0x7f800000u, 0xff800000u, 0x7fc00000u, 0xffc00000u, 0x7f800001u, 0xffc00001u,
        0x7fbfffffu, 0x00000001u, 0x80000001u, 0x007fffffu, 0x3f800000u, 0xbf800000u};
    for (int i = 0; i < 32; ++i) patterns.push_back(1u << i);
    for (int i = 0; i < 96; ++i) patterns.push_back(uint32_t(rng()()));
    auto bitCases = [&](int extra) {
        std::vector<In> cases;
        for (size_t i = 0; i < patterns.size(); i += 2) {
            In in{};
            for (size_t lane = 0; lane < 2; ++lane) {
                uint32_t v = patterns[std::min(i + lane, patterns.size() - 1)];
                in[lane * 2] = double(int32_t(v) >> 16);
                in[lane * 2 + 1] = double(v & 0xffffu);
            }
            // b, c: per lane an offset and a width with offset + width <= 32, and a pattern.
            for (size_t lane = 0; lane < 2 && extra; ++lane) {
                int off = int(rng()() % 33);
                int bits = int(rng()() % uint32_t(33 - off));
                if (i % 16 == 0) bits = 32 - off; // up to bit 31
                if (i % 16 == 2) bits = 0;
                in[4 + lane * 2] = off;
                in[4 + lane * 2 + 1] = bits;
                uint32_t ins = uint32_t(rng()());
                in[8 + lane * 2] = double(int32_t(ins) >> 16);
                in[8 + lane * 2 + 1] = double(ins & 0xffffu);
            }
            cases.push_back(in);
        }
        return cases;
    };
    auto addBits = [&](const std::string& name, const std::string& body,
                       std::function<uint32_t(const In&, size_t)> f, int extra = 0) {
        addVec(
            name, cgBits + body + cgOut, 4, 0, 0,
            [f, halves](const In& in, Out& o) {
                for (size_t lane = 0; lane < 2; ++lane) halves(f(in, lane), o, lane);
            },
            bitCases(extra));
    };
    auto popcount = [](uint32_t v) {
        int n = 0;
        for (int i = 0; i < 32; ++i) n += (v >> i) & 1; // bitCount.txt
        return n;
    };
    auto lsb = [](uint32_t v) {
        for (int i = 0; i < 32; ++i)
            if (v & (1u << i)) return i; // findLSB.txt
        return -1;
    };
    auto msbU = [](uint32_t v) {
        for (int i = 0; i < 32; ++i)
            if (v & (0x80000000u >> i)) return 31 - i;
        return -1;
    };
    addBits("bitCount", "int v0 = bitCount(x0), v1 = bitCount(x1);",
            [=](const In& in, size_t l) { return uint32_t(popcount(bitsOf(in, l))); });
    addBits("bitCount(uint)", "int v0 = bitCount((uint)x0), v1 = bitCount((uint)x1);",
            [=](const In& in, size_t l) { return uint32_t(popcount(bitsOf(in, l))); });
    addBits("findLSB", "int v0 = findLSB(x0), v1 = findLSB(x1);",
            [=](const In& in, size_t l) { return uint32_t(lsb(bitsOf(in, l))); });
    addBits("findMSB", "int v0 = findMSB(x0), v1 = findMSB(x1);", [=](const In& in, size_t l) {
        uint32_t v = bitsOf(in, l);
        if (int32_t(v) < 0) v = ~v; // findMSB.txt: a negative x counts its first zero bit
        return uint32_t(msbU(v));
    });
    addBits("findMSB(uint)", "int v0 = findMSB((uint)x0), v1 = findMSB((uint)x1);",
            [=](const In& in, size_t l) { return uint32_t(msbU(bitsOf(in, l))); });
    addBits("bitfieldReverse", "int v0 = bitfieldReverse(x0), v1 = bitfieldReverse(x1);",
            [](const In& in, size_t l) {
                uint32_t x =
                    (uint32_t(int32_t(in[l * 2])) << 16) | uint32_t(int32_t(in[l * 2 + 1]));
                uint32_t r = 0;
                for (int i = 0; i < 32; ++i) // bitfieldReverse.txt
                    if (x & (1u << i)) r |= 1u << (31 - i);
                return r;
            });
    // bitfieldExtract(x, offset, bits): bits [offset, offset + bits) of x, sign-extended for int
    // (ARB_gpu_shader5; bitfieldExtract.txt's sketch shifts by offset - 1: not followed).
    auto extract = [](uint32_t x, int off, int bits, bool isSigned) {
        if (bits == 0) return 0u;
        uint32_t f = (x >> off) & (bits == 32 ? 0xffffffffu : (1u << bits) - 1u);
        if (isSigned && bits < 32 && (f >> (bits - 1)) & 1u) f |= ~((1u << bits) - 1u);
        return f;
    };
    addBits(
        "bitfieldExtract",
        "int v0 = bitfieldExtract(x0, (int)b.x, (int)b.y), v1 = bitfieldExtract(x1, (int)b.z, "
        "(int)b.w);",
        [=](const In& in, size_t l) {
            return extract(bitsOf(in, l), int(in[4 + l * 2]), int(in[5 + l * 2]), true);
        },
        1);
    addBits(
        "bitfieldExtract(uint)",
        "int v0 = (int)bitfieldExtract((uint)x0, (int)b.x, (int)b.y), v1 = "
        "(int)bitfieldExtract((uint)x1, (int)b.z, (int)b.w);",
        [=](const In& in, size_t l) {
            return extract(bitsOf(in, l), int(in[4 + l * 2]), int(in[5 + l * 2]), false);
        },
        1);
    // bitfieldInsert(base, insert, offset, bits): bits [0, bits) of insert at offset.
    addBits(
        "bitfieldInsert",
        "int i0 = ((int)c.x << 16) | (int)c.y, i1 = ((int)c.z << 16) | (int)c.w; int v0 = "
        "bitfieldInsert(x0, i0, (int)b.x, (int)b.y), v1 = bitfieldInsert(x1, i1, (int)b.z, "
        "(int)b.w);",
        [=](const In& in, size_t l) {
            int off = int(in[4 + l * 2]), bits = int(in[5 + l * 2]);
            uint32_t ins =
                (uint32_t(int32_t(in[8 + l * 2])) << 16) | uint32_t(int32_t(in[9 + l * 2]));
            if (bits == 0) return bitsOf(in, l);
            uint32_t mask = (0xffffffffu >> (32 - bits)) << off;
            return (bitsOf(in, l) & ~mask) | ((ins << off) & mask);
        },
        1);
    // floatToIntBits / floatToRawIntBits of the bit patterns (intBitsToFloat first), and of
    // the float sweep (textures: NaN as the texture holds it).
    addBits("floatToRawIntBits(intBitsToFloat)",
            "int v0 = floatToRawIntBits(intBitsToFloat(x0)), v1 = "
            "floatToRawIntBits(intBitsToFloat(x1));",
            [=](const In& in, size_t l) { return bitsOf(in, l); });
    addBits("floatToIntBits(intBitsToFloat)",
            "int v0 = floatToIntBits(intBitsToFloat(x0)), v1 = floatToIntBits(intBitsToFloat(x1));",
            [=](const In& in, size_t l) {
                uint32_t v = bitsOf(in, l);
                float f = fromBits(v);
                return std::isnan(f) ? 0x7fc00000u : v; // floatToIntBits.txt
            });
    {
        // Denormal patterns may be flushed: accept the bits of the signed zero as well.
        for (Fn* f : {&fns[fns.size() - 2], &fns.back()}) {
            RefFn inner = f->ref;
            f->ref = [inner, bitsOf, halves](const In& in, Out& o) {
                inner(in, o);
                for (size_t lane = 0; lane < 2; ++lane) {
                    uint32_t v = bitsOf(in, lane);
                    if (isDenormal(double(fromBits(v)))) {
                        Out z;
                        halves(v & 0x80000000u, z, 0);
                        o[lane * 2].accepts.push_back(z[0].accepts[0]);
                        o[lane * 2 + 1].accepts.push_back(z[1].accepts[0]);
                    }
                }
            };
        }
    }
    addBits("intBitsToFloat", "", [](const In&, size_t) { return 0u; });
    fns.back().cg = cgBits + "r.xy = intBitsToFloat(int2(x0, x1));";
    fns.back().outs = 2;
    fns.back().ref = [bitsOf](const In& in, Out& o) {
        for (size_t lane = 0; lane < 2; ++lane) o[lane].value(double(fromBits(bitsOf(in, lane))));
    };
    {
        // floatToRawIntBits / floatToIntBits of the float sweep read from the textures.
        std::vector<float> sw = defaultSweep();
        std::vector<In> cases;
        for (size_t i = 0; i < sw.size(); i += 2) {
            In in{};
            in[0] = sw[i];
            in[1] = sw[std::min(i + 1, sw.size() - 1)];
            cases.push_back(in);
        }
        auto ref = [halves](bool canonical) {
            return [halves, canonical](const In& in, Out& o) {
                for (size_t lane = 0; lane < 2; ++lane) {
                    float f = float(in[lane]);
                    uint32_t v = 0;
                    std::memcpy(&v, &f, 4);
                    if (std::isnan(f)) {
                        if (canonical) {
                            halves(0x7fc00000u, o, lane);
                        } else { // the NaN the texture holds: any NaN pattern
                            o[lane * 2].range(32640, 32767).range(-128, -1);
                            o[lane * 2 + 1].range(0, 65535);
                        }
                        continue;
                    }
                    halves(v, o, lane);
                }
            };
        };
        const std::string body = "int v0 = F(a.x), v1 = F(a.y); r = float4(v0 >> 16, v0 & 0xffff, "
                                 "v1 >> 16, v1 & 0xffff);";
        auto with = [&](std::string fnName) {
            std::string b = body;
            for (size_t pos; (pos = b.find("F(")) != std::string::npos;) b.replace(pos, 1, fnName);
            return b;
        };
        addVec("floatToRawIntBits", with("floatToRawIntBits"), 4, 0, 0, ref(false), cases);
        addVec("floatToIntBits", with("floatToIntBits"), 4, 0, 0, ref(true), cases);
    }

    // ---------------- pack / unpack (pack.txt, unpack.txt, Appendix B): the packed bits as
    // halves (through floatToRawIntBits), Appendix B's formulas in float with round to nearest
    // even (a fused multiply-add gives the same result or the neighbour at a tie: accepted).
    auto quant = [](double a, double lo, double hi, double mul, double add,
                    std::vector<uint32_t>& outs) {
        float c = std::isnan(a) ? float(lo) : float(std::max(lo, std::min(hi, a)));
        float unfused = float(float(float(mul) * c) + float(add));
        float fused = float(double(mul) * double(c) + add);
        outs.push_back(uint32_t(std::nearbyint(unfused)));
        outs.push_back(uint32_t(std::nearbyint(fused)));
    };
    auto addPack = [&](const std::string& name, int n, double lo, double hi, double mul,
                       double add) {
        std::vector<float> sw = cat(cat(specials(), uniform(96, lo - 0.2, hi + 0.2)),
                                    {0.5f / float(mul), 1.5f / float(mul), 0.25f, 0.75f});
        std::vector<In> cases;
        for (size_t i = 0; i < sw.size(); i += size_t(n)) {
            In in{};
            for (int k = 0; k < n; ++k) in[size_t(k)] = sw[(i + size_t(k)) % sw.size()];
            for (int k = 0; k < n; ++k) in[size_t(4 + k)] = sw[(i * 7 + size_t(k) * 3) % sw.size()];
            cases.push_back(in);
        }
        const std::string sw4 = n == 2 ? ".xy" : "";
        const std::string f = name.substr(0, name.find('('));
        addVec(
            name,
            "int v0 = floatToRawIntBits(" + f + "(a" + sw4 + ")), v1 = floatToRawIntBits(" + f +
                "(b" + sw4 + ")); r = float4(v0 >> 16, v0 & 0xffff, v1 >> 16, v1 & 0xffff);",
            4, 0, 0,
            [=](const In& in, Out& o) {
                for (size_t lane = 0; lane < 2; ++lane) {
                    bool undefined = false;
                    std::vector<uint32_t> variants = {0};
                    const uint32_t width = n == 2 ? 16 : 8;
                    for (int k = 0; k < n; ++k) {
                        double a = in[lane * 4 + size_t(k)];
                        if (std::isnan(a)) undefined = true; // clamp(NaN) is undefined in GLSL
                        std::vector<uint32_t> q;
                        quant(a, lo, hi, mul, add, q);
                        std::vector<uint32_t> next;
                        for (uint32_t v : variants)
                            for (uint32_t qq : {q[0], q[1]}) {
                                uint32_t w = v | (qq << (width * uint32_t(k)));
                                if (std::find(next.begin(), next.end(), w) == next.end())
                                    next.push_back(w);
                            }
                        variants = next;
                    }
                    if (undefined) {
                        o[lane * 2].any();
                        o[lane * 2 + 1].any();
                        continue;
                    }
                    for (uint32_t v : variants) {
                        o[lane * 2].value(double(int32_t(v) >> 16));
                        o[lane * 2 + 1].value(double(v & 0xffffu));
                    }
                }
            },
            cases);
    };
    addPack("pack_4ubyte", 4, 0, 1, 255, 0);
    addPack("pack_4byte", 4, double(float(-128.0 / 127.0)), 1, 127, 128);
    addPack("pack_2ushort", 2, 0, 1, 65535, 0);
    {
        // pack_2half: each component to the nearest half (ties to even; overflow to inf; NaN
        // any NaN), y in the high 16 bits.
        auto toHalf = [](float f) -> uint32_t {
            uint32_t u = 0;
            std::memcpy(&u, &f, 4);
            uint32_t sign = (u >> 16) & 0x8000u;
            double a = std::fabs(double(f));
            if (std::isinf(f) || a >= 65520.0) return sign | 0x7c00u;
            // Representable halves: multiples of 2^-24 below 2^-14, else 11 significant bits.
            int e = a == 0 ? -25 : std::ilogb(a);
            double quantum = std::ldexp(1.0, std::max(e, -14) - 10);
            double q = std::nearbyint(a / quantum) * quantum; // ties to even (default mode)
            if (q == 0) return sign;
            int qe = std::ilogb(q);
            if (qe < -14) return sign | uint32_t(q / std::ldexp(1.0, -24));
            uint32_t mant = uint32_t((q / std::ldexp(1.0, qe) - 1.0) * 1024.0);
            return sign | (uint32_t(qe + 15) << 10) | mant;
        };
        std::vector<float> sw = cat(cat(defaultSweep(), logUniform(64, -8, 5)),
                                    {65504.0f, 65519.0f, 65520.0f, 6.1035156e-5f, 5.9604645e-8f,
                                     2.9802322e-8f, 1.0009766f, 1.00048828f, 1.00146484f});
        std::vector<In> cases;
        for (size_t i = 0; i < sw.size(); i += 2) {
            In in{};
            in[0] = sw[i];
            in[1] = sw[(i + 1) % sw.size()];
            in[4] = sw[(i * 5 + 3) % sw.size()];
            in[5] = sw[(i * 11 + 1) % sw.size()];
            cases.push_back(in);
        }
        addVec(
            "pack_2half",
            "int v0 = floatToRawIntBits(pack_2half(a.xy)), v1 = "
            "floatToRawIntBits(pack_2half(b.xy)); "
            "r = float4(v0 >> 16, v0 & 0xffff, v1 >> 16, v1 & 0xffff);",
            4, 0, 0,
            [toHalf](const In& in, Out& o) {
                for (size_t lane = 0; lane < 2; ++lane) {
                    float x = float(in[lane * 4]), y = float(in[lane * 4 + 1]);
                    if (std::isnan(y))
                        o[lane * 2].range(double(0xfc01) - 65536, -1).range(0x7c01, 0x7fff);
                    else
                        o[lane * 2].value(double(int16_t(uint16_t(toHalf(y)))));
                    if (std::isnan(x))
                        o[lane * 2 + 1].range(0x7c01, 0x7fff).range(0xfc01, 0xffff);
                    else
                        o[lane * 2 + 1].value(double(toHalf(x)));
                    // A flushed denormal float input is a signed zero half.
                }
            },
            cases);
    }
    // unpack_*: fields of 32-bit patterns (built from two 16-bit halves), scaled: one float
    // division, bound by Vulkan's 2.5 ulp (lavapipe rounds correctly; with -O the division by
    // a constant becomes a multiplication by its reciprocal, 1.25 ulp).
    auto addUnpack = [&](const std::string& name, int n, double sub, double div, double bound) {
        addVec(
            name, cgBits + "r = " + name + "(intBitsToFloat(x0))" + (n == 2 ? ".xyxy" : "") + ";",
            4, bound, 0,
            [=](const In& in, Out& o) {
                uint32_t v = bitsOf(in, 0);
                const uint32_t width = n == 2 ? 16 : 8;
                for (int k = 0; k < 4; ++k) {
                    uint32_t field = (v >> (width * uint32_t(k % n))) & ((1u << width) - 1u);
                    o[size_t(k)].value((double(field) - sub) / div);
                }
            },
            bitCases(0));
    };
    addUnpack("unpack_4ubyte", 4, 0, 255, 2.5);
    addUnpack("unpack_4byte", 4, 128, 127, 2.5);
    addUnpack("unpack_2ushort", 2, 0, 65535, 2.5);
    {
        // unpack_2half: the two halves of the pattern, exactly (NaN halves give NaN).
        auto halfValue = [](uint32_t h) {
            double s = (h & 0x8000u) ? -1 : 1;
            int e = int((h >> 10) & 0x1f);
            uint32_t m = h & 0x3ffu;
            if (e == 31) return m ? std::numeric_limits<double>::quiet_NaN() : s * kInf;
            if (e == 0) return s * std::ldexp(double(m), -24);
            return s * std::ldexp(double(m | 0x400u), e - 25);
        };
        addVec(
            "unpack_2half",
            cgBits +
                "r = float4(unpack_2half(intBitsToFloat(x0)), unpack_2half(intBitsToFloat(x1)));",
            4, 0, 0,
            [=](const In& in, Out& o) {
                for (size_t lane = 0; lane < 2; ++lane) {
                    uint32_t v = bitsOf(in, lane);
                    o[lane * 2].value(halfValue(v & 0xffffu));
                    o[lane * 2 + 1].value(halfValue(v >> 16));
                }
            },
            bitCases(0));
    }

    // pack_2half / unpack_2half at 3.30: cgc's integer emulation of packHalf2x16 (4.20).
    for (size_t i = firstIntegerFn; i < fns.size(); ++i) fns[i].glsl330 = true;

    // ---------------- inverse (inverse.txt: adjugate / determinant). Diagonally dominant
    // random matrices; the error unit is the ulp of the magnitudes entering the entry,
    // |cofactor terms| / |det| + |entry| * |det terms| / |det|.
    auto invRef = [det, m](const In& in, int n, int row, Out& o) {
        double dsc = 0;
        double d = det(in, n, dsc);
        for (int j = 0; j < n; ++j) {
            // entry (row, j) = cofactor(j, row) / det
            In minorIn{};
            int rr = 0;
            for (int r = 0; r < n; ++r) {
                if (r == j) continue;
                int cc = 0;
                for (int c = 0; c < n; ++c) {
                    if (c == row) continue;
                    minorIn[size_t(rr * 4 + cc)] = m(in, r, c);
                    ++cc;
                }
                ++rr;
            }
            double msc = 0;
            double cof = n == 1 ? 1 : ((j + row) % 2 ? -1 : 1) * (n - 1 == 1 ? minorIn[0] : 0);
            if (n - 1 > 1)
                cof = ((j + row) % 2 ? -1 : 1) * det(minorIn, n - 1, msc);
            else
                msc = std::fabs(minorIn[0]);
            double v = cof / d;
            if (d == 0) {
                if (cof == 0)
                    o[size_t(j)].nan();
                else
                    o[size_t(j)].value(kInf).value(-kInf);
                continue;
            }
            o[size_t(j)].value(v).withScale((msc + std::fabs(v) * dsc) / std::fabs(d));
        }
    };
    auto matCases = [](int n, int count) {
        std::vector<In> cases = randomCases(count, [] { return unitRand() * 4; });
        for (In& in : cases)
            for (int k = 0; k < n; ++k)
                in[size_t(k * 4 + k)] = double(float(in[size_t(k * 4 + k)] + 8));
        // Singular: rows 0 and 1 equal (det exactly 0): inf or NaN entries.
        In s{};
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) s[size_t(r * 4 + c)] = double((r == 1 ? 0 : r) * 3 + c + 1);
        cases.push_back(s);
        return cases;
    };
    for (int row = 0; row < 4; ++row)
        addVec(
            "inverse(float4x4)[" + std::to_string(row) + "]",
            "r = inverse(float4x4(a, b, c, d))[" + std::to_string(row) + "];", 4, 4, 0,
            [invRef, row](const In& in, Out& o) { invRef(in, 4, row, o); }, matCases(4, 48));
    for (int row = 0; row < 3; ++row)
        addVec(
            "inverse(float3x3)[" + std::to_string(row) + "]",
            "r.xyz = inverse(float3x3(a.xyz, b.xyz, c.xyz))[" + std::to_string(row) + "];", 3, 4, 0,
            [invRef, row](const In& in, Out& o) { invRef(in, 3, row, o); }, matCases(3, 48));
    addVec(
        "inverse(float2x2)", "float2x2 i = inverse(float2x2(a.xy, b.xy)); r = float4(i[0], i[1]);",
        4, 4, 0,
        [invRef](const In& in, Out& o) {
            Out r0, r1;
            invRef(in, 2, 0, r0);
            invRef(in, 2, 1, r1);
            o[0] = r0[0];
            o[1] = r0[1];
            o[2] = r1[0];
            o[3] = r1[1];
        },
        matCases(2, 64));
    for (size_t i = firstIntegerFn; i < fns.size(); ++i) fns[i].optimized = true;
}

} // namespace stdlib_conformance

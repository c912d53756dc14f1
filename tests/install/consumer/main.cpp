// A program outside the cgc tree that uses the installed library: compiles a Cg fragment
// program to GLSL 4.50 and prints it (tests/install/check_install.sh checks the text).
#include <cgc/compiler.h>
#include <cgc/version.h>

#include <cstdio>

int main() {
    const char* source = "uniform sampler2D decal : TEXUNIT2;\n"
                         "float4 main_f(float2 uv : TEXCOORD0) : COLOR\n"
                         "{\n"
                         "    return tex2D(decal, uv) * 0.5;\n"
                         "}\n";
    cgc::CompileOptions options;
    options.profile = "glslf";
    options.entry = "main_f";
    options.profileOptions.push_back("version=450");
    cgc::CompileResult result = cgc::compileSource(source, "consumer.cg", options);
    if (!result.success) {
        std::fprintf(stderr, "%s", result.diagnosticText.c_str());
        return 1;
    }
    std::printf("// built against cgc %s\n%s", CGC_VERSION, result.output.c_str());
    return 0;
}

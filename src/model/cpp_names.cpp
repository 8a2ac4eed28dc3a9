#include "model/cpp_names.hpp"

#include <cctype>
#include <set>

#include "model/expression.hpp"

namespace eomgen {

std::string cpp_name_problem(const std::string& name) {
    static const std::set<std::string> keywords{
        "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch",
        "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr",
        "constinit", "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default", "delete",
        "do", "double", "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float", "for",
        "friend", "goto", "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq",
        "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register", "reinterpret_cast",
        "requires", "return", "short", "signed", "sizeof", "static", "static_assert", "static_cast", "struct",
        "switch", "template", "this", "thread_local", "throw", "true", "try", "typedef", "typeid", "typename",
        "union", "unsigned", "using", "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq",
        // Identifiers with a special meaning in some places.
        "final", "override", "import", "module"};
    // Macros of <cmath>, <cerrno>, <cstdio>, <cstdlib>, <cassert>, <climits>, <cfloat> and
    // the GNU compilers' predefined macros without an underscore.
    static const std::set<std::string> macros{
        "errno", "EOF", "NULL", "assert", "stdin", "stdout", "stderr", "EXIT_SUCCESS", "EXIT_FAILURE", "RAND_MAX",
        "BUFSIZ", "FILENAME_MAX", "FOPEN_MAX", "L_tmpnam", "TMP_MAX", "SEEK_SET", "SEEK_CUR", "SEEK_END",
        "EDOM", "ERANGE", "EILSEQ", "INFINITY", "NAN", "HUGE_VAL", "HUGE_VALF", "HUGE_VALL", "MB_CUR_MAX",
        "CHAR_BIT", "CHAR_MAX", "CHAR_MIN", "INT_MAX", "INT_MIN", "LONG_MAX", "LONG_MIN", "UINT_MAX", "ULONG_MAX",
        "SHRT_MAX", "SHRT_MIN", "USHRT_MAX", "SCHAR_MAX", "SCHAR_MIN", "UCHAR_MAX", "LLONG_MAX", "LLONG_MIN",
        "ULLONG_MAX", "MB_LEN_MAX", "math_errhandling", "MATH_ERRNO", "MATH_ERREXCEPT", "isnan", "isinf",
        "isfinite", "signbit", "fpclassify", "isnormal", "linux", "unix", "i386", "i686", "x86_64"};
    // Namespaces and names the generated header uses itself.
    static const std::set<std::string> header_names{"Eigen", "std", "eom", "Scalar"};
    if (keywords.count(name)) return "is a C++ keyword";
    if (macros.count(name)) return "is a macro of the C and C++ libraries or of the compiler";
    for (const char* prefix : {"M_", "FP_", "FLT_", "DBL_", "LDBL_", "EIGEN_", "INT8_", "INT16_", "INT32_", "INT64_"})
        if (name.rfind(prefix, 0) == 0) return std::string("starts with ") + prefix + ", as macros of the C and C++ libraries do";
    if (header_names.count(name)) return "is a name the generated C++ uses itself";
    // _Upper and __ are the implementation's; _lower is eomgen's (its temporaries are
    // _c0, _dm0, _f0, ...). _0 (a URDF name that starts with a digit) is free.
    if (name.size() > 1 && name[0] == '_' && !std::isdigit(static_cast<unsigned char>(name[1])))
        return "starts with '_' and a letter or '_' (reserved for eomgen's and the compiler's own names)";
    if (name.find("__") != std::string::npos) return "contains '__' (reserved for the C++ implementation)";
    return "";
}

std::string namespace_problem(const std::string& ns) {
    for (size_t begin = 0;;) {
        const size_t end = ns.find("::", begin);
        const std::string part = ns.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
        if (!is_identifier(part))
            return "'" + ns + "' is not a C++ namespace name (NAME or NAME::NAME..., each NAME [A-Za-z_][A-Za-z0-9_]*)";
        if (const std::string problem = cpp_name_problem(part); !problem.empty() && part != "eom")
            return "'" + ns + "': '" + part + "' " + problem;
        if (end == std::string::npos) return "";
        begin = end + 2;
    }
}

std::string temporary_prefix(const Model& model, const std::string& wanted) {
    std::string prefix = wanted;
    auto clashes = [&](const std::string& p) {
        for (const auto& [name, sym] : model.symbols()) {
            (void)sym;
            if (name.compare(0, p.size(), p) == 0) {
                const std::string rest = name.substr(p.size());
                if (!rest.empty() && rest.find_first_not_of("0123456789") == std::string::npos) return true;
            }
        }
        return false;
    };
    while (clashes(prefix)) prefix += "_";
    return prefix;
}

}  // namespace eomgen

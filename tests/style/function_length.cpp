// shadestep_function_length ROOT ALLOW_LIST [MAX_LINES] FOLDER...: no function in the C++ sources
// (.cpp, .hpp) under ROOT/FOLDER may be longer than MAX_LINES (default 120) lines, counted from
// the first line of its declaration to its closing brace. The functions that still are longer are
// listed in ALLOW_LIST, one "path name" a line ('#' starts a comment); the list may only shrink:
// a listed function that is no longer too long, or that no longer exists, fails the check too, so
// whoever shortens one also takes it off the list. Exit 0 when the tree and the list agree, 1 when
// not (one line per difference on stderr), 2 on bad arguments.
//
// What counts as a function: a brace block at namespace or class scope whose declaration has a
// parameter list and no '=' (so not a brace-initialized table), and that is not a namespace,
// class, struct, union or enum. Lambdas and local classes belong to the function around them.
// Comments, string and character literals (raw strings too) and preprocessor lines are skipped.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Function {
    std::string path;  // relative to the root, with '/'
    std::string name;  // the identifier before the parameter list (Class::method as written)
    int first_line = 0;
    int lines = 0;
};

// The source with comments, literals and preprocessor lines blanked to spaces (newlines kept, so
// line numbers stay).
std::string code_only(const std::string& s) {
    std::string out = s;
    std::size_t i = 0;
    const std::size_t n = s.size();
    bool line_start = true;
    auto blank = [&](std::size_t from, std::size_t to) {
        for (std::size_t k = from; k < to && k < n; ++k)
            if (out[k] != '\n') out[k] = ' ';
    };
    while (i < n) {
        const char c = s[i];
        if (line_start && c == '#') {  // a preprocessor line, with its continuations
            std::size_t j = i;
            while (j < n && !(s[j] == '\n' && (j == 0 || s[j - 1] != '\\'))) ++j;
            blank(i, j);
            i = j;
            continue;
        }
        if (c == '\n') line_start = true;
        else if (!std::isspace(static_cast<unsigned char>(c))) line_start = false;
        if (c == '/' && i + 1 < n && s[i + 1] == '/') {
            std::size_t j = s.find('\n', i);
            if (j == std::string::npos) j = n;
            blank(i, j);
            i = j;
        } else if (c == '/' && i + 1 < n && s[i + 1] == '*') {
            std::size_t j = s.find("*/", i + 2);
            j = j == std::string::npos ? n : j + 2;
            blank(i, j);
            i = j;
        } else if (c == 'R' && i + 1 < n && s[i + 1] == '"' &&
                   (i == 0 || !(std::isalnum(static_cast<unsigned char>(s[i - 1])) || s[i - 1] == '_'))) {
            const std::size_t open = s.find('(', i + 2);
            if (open == std::string::npos) break;
            const std::string end = ")" + s.substr(i + 2, open - i - 2) + "\"";
            std::size_t j = s.find(end, open);
            j = j == std::string::npos ? n : j + end.size();
            blank(i, j);
            i = j;
        } else if (c == '"' || (c == '\'' && !(i > 0 && std::isxdigit(static_cast<unsigned char>(s[i - 1]))))) {
            // A string or character literal ('\'' after a digit is C++14's digit separator).
            std::size_t j = i + 1;
            while (j < n && s[j] != c && s[j] != '\n') j += s[j] == '\\' ? 2 : 1;
            blank(i, j + 1);
            i = j + 1;
        } else {
            ++i;
        }
    }
    return out;
}

std::string trim(const std::string& s) {
    const std::size_t b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// Whether a declaration head opens a scope that holds functions (namespace, class...).
bool is_container(std::string head) {
    head = trim(head);
    if (head.rfind("template", 0) == 0) {  // template <...> struct X
        int depth = 0;
        std::size_t k = 8;
        for (; k < head.size(); ++k) {
            if (head[k] == '<') ++depth;
            else if (head[k] == '>' && --depth == 0) break;
        }
        head = trim(head.substr(std::min(k + 1, head.size())));
    }
    for (const char* kw : {"namespace", "class", "struct", "union", "enum", "extern"}) {
        const std::size_t len = std::char_traits<char>::length(kw);
        if (head.compare(0, len, kw) == 0 && (head.size() == len || (!std::isalnum(static_cast<unsigned char>(head[len])) && head[len] != '_')))
            return true;
    }
    return false;
}

// The function's name: the identifier (with its Class:: qualifiers, or operator...) just before
// the head's first '(' at template depth 0; "" when the head has no parameter list or is a table.
std::string function_name(const std::string& head) {
    int angle = 0, depth = 0;
    std::size_t paren = std::string::npos;
    for (std::size_t k = 0; k < head.size(); ++k) {
        const char c = head[k];
        if (c == '<') ++angle;
        else if (c == '>' && angle > 0) --angle;
        else if (c == ')') --depth;
        else if (c == '=' && angle == 0 && depth == 0) {
            // "operator=" / "operator==" is a name, any other '=' before the parameters a table.
            const std::string before = trim(head.substr(0, k));
            if (before.size() < 8 || before.compare(before.size() - 8, 8, "operator") != 0) return "";
        } else if (c == '(') {
            if (paren == std::string::npos) paren = k;
            ++depth;
        }
    }
    if (paren == std::string::npos) return "";
    std::size_t end = paren;
    while (end > 0 && std::isspace(static_cast<unsigned char>(head[end - 1]))) --end;
    std::size_t begin = end;
    while (begin > 0) {
        const char c = head[begin - 1];
        if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '~') --begin;
        else break;
    }
    std::string name = head.substr(begin, end - begin);
    if (name.empty()) return "";
    for (const char* kw : {"if", "for", "while", "switch", "catch", "return", "sizeof", "alignas", "decltype"})
        if (name == kw) return "";
    return name;
}

std::vector<Function> functions_in(const fs::path& file, const std::string& rel) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string code = code_only(buffer.str());

    std::vector<Function> out;
    struct Scope {
        bool container;
        std::size_t function = std::string::npos;  // index into out when this brace opens a function
    };
    std::vector<Scope> scopes;
    std::size_t head_begin = 0;  // where the current declaration's text starts
    int line = 1, head_line = 1;
    bool head_empty = true;
    int paren = 0;  // ( ) depth inside the current head
    for (std::size_t k = 0; k < code.size(); ++k) {
        const char c = code[k];
        if (c == '\n') {
            ++line;
            continue;
        }
        const bool at_container = scopes.empty() || scopes.back().container;
        if (!at_container) {  // inside a function (or a table): only the braces matter
            if (c == '{') scopes.push_back({false});
            else if (c == '}') {
                const Scope closed = scopes.back();
                scopes.pop_back();
                if (closed.function != std::string::npos) out[closed.function].lines = line - out[closed.function].first_line + 1;
                head_begin = k + 1;
                head_empty = true;
            }
            continue;
        }
        if (head_empty && !std::isspace(static_cast<unsigned char>(c))) {
            head_empty = false;
            head_line = line;
            head_begin = k;
        }
        if (c == '(') ++paren;
        else if (c == ')') --paren;
        else if (c == '{' && paren == 0) {
            const std::string head = code.substr(head_begin, k - head_begin);
            if (is_container(head) || trim(head).empty()) {
                scopes.push_back({true});
            } else if (std::string name = function_name(head); !name.empty()) {
                out.push_back(Function{rel, name, head_line, 0});
                scopes.push_back({false, out.size() - 1});
            } else {
                scopes.push_back({false});  // a table, an enum's list, an initializer
            }
            head_empty = true;
        } else if ((c == ';' || c == '}') && paren == 0) {
            if (c == '}' && !scopes.empty()) scopes.pop_back();
            head_empty = true;
        } else if (c == ':' && paren == 0) {
            // "public:" / "private:" / "protected:" end a head; so does a label-like access specifier.
            const std::string head = trim(code.substr(head_begin, k - head_begin));
            if (head == "public" || head == "private" || head == "protected") head_empty = true;
        }
    }
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 4) {
        std::cerr << "usage: shadestep_function_length ROOT ALLOW_LIST [MAX_LINES] FOLDER...\n";
        return 2;
    }
    const fs::path root = argv[1];
    const fs::path allow_path = argv[2];
    int arg = 3;
    int max_lines = 120;
    if (std::all_of(argv[3], argv[3] + std::char_traits<char>::length(argv[3]), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
        max_lines = std::atoi(argv[3]);
        ++arg;
    }

    std::set<std::pair<std::string, std::string>> allowed;
    {
        std::ifstream in(allow_path);
        if (!in) {
            std::cerr << allow_path.string() << ": cannot open the allow-list\n";
            return 2;
        }
        std::string text;
        int number = 0;
        while (std::getline(in, text)) {
            ++number;
            text = trim(text.substr(0, text.find('#')));
            if (text.empty()) continue;
            std::istringstream words(text);
            std::string path, name, extra;
            if (!(words >> path >> name) || (words >> extra)) {
                std::cerr << allow_path.string() << ":" << number << ": expected \"path name\", got \"" << text << "\"\n";
                return 2;
            }
            allowed.insert({path, name});
        }
    }

    std::vector<Function> too_long;
    std::set<std::pair<std::string, std::string>> seen;  // every function found, for the stale entries
    for (; arg < argc; ++arg) {
        const fs::path folder = root / argv[arg];
        if (!fs::is_directory(folder)) {
            std::cerr << folder.string() << ": not a folder\n";
            return 2;
        }
        std::vector<fs::path> files;
        for (const auto& entry : fs::recursive_directory_iterator(folder)) {
            const std::string ext = entry.path().extension().string();
            if (entry.is_regular_file() && (ext == ".cpp" || ext == ".hpp")) files.push_back(entry.path());
        }
        std::sort(files.begin(), files.end());
        for (const fs::path& file : files) {
            const std::string rel = fs::relative(file, root).generic_string();
            for (const Function& f : functions_in(file, rel)) {
                seen.insert({f.path, f.name});
                if (f.lines > max_lines) too_long.push_back(f);
            }
        }
    }

    int failures = 0;
    std::set<std::pair<std::string, std::string>> still_long;
    for (const Function& f : too_long) {
        still_long.insert({f.path, f.name});
        if (allowed.count({f.path, f.name})) {
            std::cout << "allowed for now: " << f.path << ":" << f.first_line << ": " << f.name << " is " << f.lines << " lines\n";
        } else {
            std::cerr << f.path << ":" << f.first_line << ": " << f.name << " is " << f.lines << " lines; the limit is "
                      << max_lines << " (cut it into named steps)\n";
            ++failures;
        }
    }
    for (const auto& [path, name] : allowed) {
        if (!still_long.count({path, name})) {
            std::cerr << allow_path.string() << ": \"" << path << " " << name << "\" is "
                      << (seen.count({path, name}) ? "no longer over the limit" : "not a function of the tree any more")
                      << ": take it off the list\n";
            ++failures;
        }
    }
    if (failures == 0) std::cout << "every function is at most " << max_lines << " lines, but for the " << allowed.size() << " listed\n";
    return failures == 0 ? 0 : 1;
}

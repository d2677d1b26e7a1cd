// The documentation's commands, run as a reader runs them: every ```sh block of
// a page (README.md, docs/*.md) is a shell session, each `$ ` line a command run
// in a scratch folder against the built tool; its exit status is checked always
// and its output where the page shows it. The convention is in docs/testing.md
// ("The documentation is tested").
//
// usage: doc_commands --tool BIN --source DIR PAGE.md
//
// Exit status 0 when every command did what its page says; 1 with one report
// per command that did not (the page's line, the command, the status, the first
// line that differs); 2 for a page that breaks the convention (a `$ ` command
// outside a ```sh block, a ```sh block that does not start with one, a
// not-run marker without its reason).
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Command {
    std::size_t line = 0;            // where the `$ ` line is on the page
    std::string text;                // the command, continuation lines included
    std::vector<std::string> shown;  // the output the page shows (may be empty)
    int expected_status = 0;         // 0, or N from a last shown line `[exit N]`
};

struct Block {
    std::size_t line = 0;  // the fence's line
    std::string not_run;   // the reason, when marked not run
    std::vector<Command> commands;
};

struct Page {
    std::vector<Block> blocks;
    std::vector<std::string> problems;  // breaks of the convention
};

std::string rstrip(std::string s) {
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.pop_back();
    return s;
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) lines.push_back(rstrip(line));
    return lines;
}

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// A fence: optional indentation, then ``` or ~~~ (three or more), then the info string.
bool fence_of(const std::string& line, std::size_t& indent, std::string& marker, std::string& info) {
    indent = line.find_first_not_of(' ');
    if (indent == std::string::npos || indent > 3 + 4) return false;  // list items indent their fences
    const char c = line[indent];
    if (c != '`' && c != '~') return false;
    std::size_t n = indent;
    while (n < line.size() && line[n] == c) ++n;
    if (n - indent < 3) return false;
    marker = line.substr(indent, n - indent);
    const std::size_t start = line.find_first_not_of(' ', n);
    info = start == std::string::npos ? "" : line.substr(start);
    return true;
}

// `<!-- not run: REASON -->` on the line right before a ```sh fence: true and the
// reason (empty when it gives none) when `line` is such a marker. (No std::regex:
// GCC 12 warns inside it at -O1 with the sanitizers.)
bool not_run_marker(const std::string& line, std::string& reason) {
    const std::size_t open = line.find("<!--"), close = line.rfind("-->");
    if (open == std::string::npos || close == std::string::npos || close < open) return false;
    std::string inner = line.substr(open + 4, close - open - 4);
    const std::size_t first = inner.find_first_not_of(' ');
    inner = first == std::string::npos ? "" : rstrip(inner.substr(first));
    if (inner.rfind("not run", 0) != 0) return false;
    reason = inner.size() > 7 && inner[7] == ':' ? inner.substr(8) : "";
    const std::size_t start = reason.find_first_not_of(' ');
    reason = start == std::string::npos ? "" : reason.substr(start);
    return true;
}

// A last shown line `[exit N]`: true and N.
bool exit_line(const std::string& line, int& status) {
    if (line.size() < 8 || line.rfind("[exit ", 0) != 0 || line.back() != ']') return false;
    const std::string digits = line.substr(6, line.size() - 7);
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) return false;
    status = std::stoi(digits);
    return true;
}

Page parse(const std::string& name, const std::vector<std::string>& lines) {
    Page page;
    const auto problem = [&](std::size_t line, const std::string& what) {
        page.problems.push_back(name + ":" + std::to_string(line) + ": " + what);
    };
    for (std::size_t i = 0; i < lines.size(); ++i) {
        std::size_t indent = 0;
        std::string marker, info;
        if (!fence_of(lines[i], indent, marker, info)) {
            // An indented code block showing a command that would never be run.
            const std::string& l = lines[i];
            const std::size_t first = l.find_first_not_of(' ');
            if (first != std::string::npos && first >= 4 && l.compare(first, 2, "$ ") == 0)
                problem(
                    i + 1,
                    "a command shown outside a ```sh block is never run: put it in one (docs/testing.md)");
            continue;
        }
        const std::size_t open = i;
        const std::string language = info.substr(0, info.find(' '));
        std::vector<std::string> body;
        for (++i; i < lines.size(); ++i) {
            std::size_t close_indent = 0;
            std::string close_marker, close_info;
            if (fence_of(lines[i], close_indent, close_marker, close_info) && close_info.empty() &&
                close_marker[0] == marker[0] && close_marker.size() >= marker.size())
                break;
            const std::string& l = lines[i];
            std::size_t strip = 0;
            while (strip < indent && strip < l.size() && l[strip] == ' ') ++strip;
            body.push_back(l.substr(strip));
        }
        if (language != "sh") {
            for (std::size_t k = 0; k < body.size(); ++k)
                if (body[k].rfind("$ ", 0) == 0)
                    problem(open + 2 + k, "a command in a ```" + language +
                                              " block is never run: make the block ```sh (docs/testing.md)");
            continue;
        }
        Block block;
        block.line = open + 1;
        std::string reason;
        if (open > 0 && not_run_marker(lines[open - 1], reason)) {
            block.not_run = reason;
            if (reason.empty()) problem(open, "a not-run marker must say why: <!-- not run: REASON -->");
        }
        std::size_t k = 0;
        while (k < body.size() && body[k].empty()) ++k;
        if (k < body.size() && body[k].rfind("$ ", 0) != 0)
            problem(open + 2 + k,
                    "a ```sh block starts with a command, '$ ' then the command (docs/testing.md)");
        while (k < body.size()) {
            if (body[k].rfind("$ ", 0) != 0) {
                ++k;
                continue;
            }
            Command c;
            c.line = open + 2 + k;
            c.text = body[k].substr(2);
            while (!c.text.empty() && c.text.back() == '\\' && k + 1 < body.size())
                c.text += "\n" + body[++k];
            for (++k; k < body.size() && body[k].rfind("$ ", 0) != 0; ++k) c.shown.push_back(body[k]);
            while (!c.shown.empty() && c.shown.back().empty()) c.shown.pop_back();
            if (!c.shown.empty() && exit_line(c.shown.back(), c.expected_status)) c.shown.pop_back();
            block.commands.push_back(c);
        }
        page.blocks.push_back(block);
    }
    return page;
}

// A shown line against an output line: equal, or, where the shown line holds
// `...`, the rest of it matched around any text there.
bool line_matches(const std::string& shown, const std::string& actual) {
    const std::size_t dots = shown.find("...");
    if (dots == std::string::npos) return shown == actual;
    const std::string head = shown.substr(0, dots), tail = shown.substr(dots + 3);
    if (actual.compare(0, head.size(), head) != 0) return false;
    for (std::size_t at = head.size(); at <= actual.size(); ++at)
        if (line_matches(tail, actual.substr(at))) return true;
    return false;
}

// The shown lines against the output: a line `...` alone stands for any lines,
// none included. Returns the shown line (index) where the match fails last,
// or -1 when it matches.
long lines_match(const std::vector<std::string>& shown, const std::vector<std::string>& actual) {
    // match[i][j]: shown[i..] matches actual[j..]
    std::vector<std::vector<char>> match(shown.size() + 1, std::vector<char>(actual.size() + 1, 0));
    match[shown.size()][actual.size()] = 1;
    for (std::size_t i = shown.size(); i-- > 0;) {
        for (std::size_t j = actual.size() + 1; j-- > 0;) {
            if (shown[i] == "...")
                match[i][j] = match[i + 1][j] || (j < actual.size() && match[i][j + 1]);
            else
                match[i][j] = j < actual.size() && line_matches(shown[i], actual[j]) && match[i + 1][j + 1];
        }
    }
    if (match[0][0]) return -1;
    // The first shown line that no alignment gets past, for the report.
    std::size_t i = 0, j = 0;
    while (i < shown.size()) {
        if (shown[i] == "...") {
            ++i;
            continue;
        }
        if (j < actual.size() && line_matches(shown[i], actual[j])) {
            ++i;
            ++j;
            continue;
        }
        break;
    }
    return static_cast<long>(i);
}

std::string shell_word(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// The scratch folder a page's commands run in: what a reader's checkout has
// that the commands use (copies of data/ and tests/data/, so that no command
// can change the repository), and the tool as build/host/bin/halftruck and on
// PATH as halftruck.
std::string make_scratch(const std::string& tool, const std::string& source) {
    char pattern[] = "/tmp/halftruck-docs-XXXXXX";
    if (!::mkdtemp(pattern)) return "";
    const fs::path dir = pattern;
    const auto options = fs::copy_options::recursive;
    fs::copy(fs::path(source) / "data", dir / "data", options);
    fs::create_directories(dir / "tests");
    fs::copy(fs::path(source) / "tests" / "data", dir / "tests" / "data", options);
    fs::create_directories(dir / "build" / "host" / "bin");
    fs::create_directories(dir / "bin");
    fs::create_directories(dir / "docs");
    fs::create_symlink(fs::absolute(tool), dir / "build" / "host" / "bin" / "halftruck");
    fs::create_symlink(fs::absolute(tool), dir / "bin" / "halftruck");
    return dir.string();
}

struct Run {
    int status = -1;
    std::vector<std::string> output;  // stdout and stderr, as a terminal shows them
    double seconds = 0.0;
};

Run run(const std::string& dir, const std::string& command) {
    const std::string out = dir + "/.doc_command_output";
    const std::string script = "exec 2>&1; set -o pipefail; " + command;
    const std::string line = "cd " + shell_word(dir) + " && PATH=" + shell_word(dir + "/bin") +
                             ":\"$PATH\" timeout 300 bash -c " + shell_word(script) + " >" + shell_word(out) +
                             " </dev/null";
    const auto started = std::chrono::steady_clock::now();
    const int status = std::system(line.c_str());
    Run r;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.output = lines_of(read_file(out));
    std::remove(out.c_str());
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    std::string tool, source, page_path;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--tool" && i + 1 < argc)
            tool = argv[++i];
        else if (a == "--source" && i + 1 < argc)
            source = argv[++i];
        else
            page_path = a;
    }
    if (tool.empty() || source.empty() || page_path.empty()) {
        std::fprintf(stderr, "usage: doc_commands --tool BIN --source DIR PAGE.md\n");
        return 2;
    }
    const std::string name = fs::relative(page_path, source).string();
    const std::string text = read_file(page_path);
    if (text.empty()) {
        std::fprintf(stderr, "%s: cannot read the page\n", page_path.c_str());
        return 2;
    }
    const Page page = parse(name, lines_of(text));
    for (const std::string& p : page.problems) std::fprintf(stderr, "%s\n", p.c_str());
    if (!page.problems.empty()) return 2;

    const std::string dir = make_scratch(tool, source);
    if (dir.empty()) {
        std::fprintf(stderr, "cannot make a scratch folder\n");
        return 2;
    }
    int failures = 0, ran = 0, skipped = 0;
    for (const Block& block : page.blocks) {
        if (!block.not_run.empty()) {
            skipped += static_cast<int>(block.commands.size());
            std::printf("%s:%zu: not run (%s)\n", name.c_str(), block.line, block.not_run.c_str());
            continue;
        }
        for (const Command& c : block.commands) {
            const Run r = run(dir, c.text);
            ++ran;
            std::printf("%s:%zu: $ %s  [exit %d, %.1f s]\n", name.c_str(), c.line, c.text.c_str(), r.status,
                        r.seconds);
            bool ok = true;
            if (r.status != c.expected_status) {
                std::printf("  FAILED: exit status %d, the page expects %d\n", r.status, c.expected_status);
                ok = false;
            }
            if (!c.shown.empty()) {
                const long at = lines_match(c.shown, r.output);
                if (at >= 0) {
                    std::printf("  FAILED: the output differs from the page's");
                    if (static_cast<std::size_t>(at) < c.shown.size())
                        std::printf(" from its line %zu: '%s'", c.line + 1 + static_cast<std::size_t>(at),
                                    c.shown[static_cast<std::size_t>(at)].c_str());
                    std::printf("\n");
                    ok = false;
                }
            }
            if (!ok) {
                ++failures;
                std::printf("  the command printed (%zu lines):\n", r.output.size());
                for (std::size_t k = 0; k < r.output.size() && k < 40; ++k)
                    std::printf("  | %s\n", r.output[k].c_str());
                if (r.output.size() > 40) std::printf("  | ...\n");
            }
        }
    }
    std::error_code ignored;
    fs::remove_all(dir, ignored);
    std::printf("%s: %d commands run, %d failed; %d not run\n", name.c_str(), ran, failures, skipped);
    return failures ? 1 : 0;
}

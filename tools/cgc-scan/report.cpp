// cgc-scan's reports: the tables at the end of a run, JUnit XML for CI dashboards, JSON for
// scripts. Design note: one outcome list feeds all three, so their counts always agree; a
// JUnit suite is a reporting folder (what a CI page groups by), a test case one compile, link
// or script problem.
#include "scan.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>

namespace cgc_scan {

namespace {

const char* kindName(Outcome::Kind k) {
    switch (k) {
    case Outcome::Kind::Compile:
        return "compile";
    case Outcome::Kind::Link:
        return "link";
    case Outcome::Kind::Scan:
        return "scan";
    }
    return "?";
}

struct Tally {
    size_t total = 0, failed = 0;
};

std::map<std::string, Tally> byFolder(const std::vector<Outcome>& outcomes) {
    std::map<std::string, Tally> t;
    for (const Outcome& o : outcomes) {
        ++t[o.folder].total;
        t[o.folder].failed += !o.ok;
    }
    return t;
}

std::map<std::string, size_t> byCode(const std::vector<Outcome>& outcomes) {
    std::map<std::string, size_t> t;
    for (const Outcome& o : outcomes)
        if (!o.ok) ++t[o.code];
    return t;
}

// XML text: the five escapes, and characters XML 1.0 cannot hold at all dropped.
std::string xmlEscape(const std::string& s) {
    std::string out;
    for (char ch : s) {
        unsigned char c = static_cast<unsigned char>(ch);
        switch (ch) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&apos;";
            break;
        default:
            if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') break;
            out += ch;
        }
    }
    return out;
}

// Diagnostics may hold bytes of a source file that are not UTF-8; JSON needs UTF-8.
std::string validUtf8(const std::string& s) {
    std::string out;
    for (size_t i = 0; i < s.size();) {
        unsigned char c = static_cast<unsigned char>(s[i]);
        size_t len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
        bool ok = len != 0 && i + len <= s.size();
        for (size_t k = 1; ok && k < len; ++k)
            ok = (static_cast<unsigned char>(s[i + k]) >> 6) == 2;
        if (ok) {
            out.append(s, i, len);
            i += len;
        } else {
            out += '?';
            ++i;
        }
    }
    return out;
}

} // namespace

void printSummaryTables(std::ostream& os, const std::vector<Outcome>& outcomes) {
    auto folders = byFolder(outcomes);
    size_t width = 6;
    for (auto& [name, _] : folders) width = std::max(width, name.size());
    os << '\n'
       << std::left << std::setw(int(width)) << "folder"
       << "  checks  passed  failed\n";
    size_t total = 0, failed = 0;
    for (auto& [name, t] : folders) {
        os << std::left << std::setw(int(width)) << name << std::right << "  " << std::setw(6)
           << t.total << "  " << std::setw(6) << t.total - t.failed << "  " << std::setw(6)
           << t.failed << '\n';
        total += t.total;
        failed += t.failed;
    }
    os << std::left << std::setw(int(width)) << "total" << std::right << "  " << std::setw(6)
       << total << "  " << std::setw(6) << total - failed << "  " << std::setw(6) << failed << "\n";
    auto codes = byCode(outcomes);
    if (!codes.empty()) {
        os << "\ncode    failures\n";
        for (auto& [code, n] : codes)
            os << std::left << std::setw(6) << code << "  " << std::right << std::setw(8) << n
               << '\n';
    }
}

std::string junitXml(const std::vector<Outcome>& outcomes, const ProfileSet& set) {
    std::ostringstream x;
    size_t failures = 0;
    double seconds = 0;
    for (const Outcome& o : outcomes) {
        failures += !o.ok;
        seconds += o.seconds;
    }
    x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    x << "<testsuites name=\"cgc-scan " << xmlEscape(set.name) << "\" tests=\"" << outcomes.size()
      << "\" failures=\"" << failures << "\" time=\"" << seconds << "\">\n";
    for (auto& [folder, tally] : byFolder(outcomes)) {
        double t = 0;
        for (const Outcome& o : outcomes)
            if (o.folder == folder) t += o.seconds;
        x << "  <testsuite name=\"" << xmlEscape(folder) << "\" tests=\"" << tally.total
          << "\" failures=\"" << tally.failed << "\" errors=\"0\" time=\"" << t << "\">\n";
        for (const Outcome& o : outcomes) {
            if (o.folder != folder) continue;
            x << "    <testcase classname=\"" << xmlEscape(folder) << "\" name=\""
              << xmlEscape(o.name) << "\" time=\"" << o.seconds << "\"";
            if (o.ok) {
                x << "/>\n";
                continue;
            }
            x << ">\n      <failure type=\"" << xmlEscape(o.code) << "\" message=\""
              << xmlEscape(o.code + ": " + o.message) << "\">" << xmlEscape(o.log)
              << "</failure>\n    </testcase>\n";
        }
        x << "  </testsuite>\n";
    }
    x << "</testsuites>\n";
    return x.str();
}

std::string jsonReport(const std::vector<Outcome>& outcomes, const ProfileSet& set) {
    nlohmann::ordered_json j;
    size_t failed = 0;
    for (const Outcome& o : outcomes) failed += !o.ok;
    j["tool"] = "cgc-scan";
    j["version"] = cgc::versionString();
    j["profileSet"] = set.name;
    j["checks"] = outcomes.size();
    j["passed"] = outcomes.size() - failed;
    j["failed"] = failed;
    nlohmann::ordered_json folders = nlohmann::ordered_json::object();
    for (auto& [name, t] : byFolder(outcomes))
        folders[validUtf8(name)] = {
            {"checks", t.total}, {"passed", t.total - t.failed}, {"failed", t.failed}};
    j["folders"] = folders;
    nlohmann::ordered_json codes = nlohmann::ordered_json::object();
    for (auto& [code, n] : byCode(outcomes)) codes[code] = n;
    j["codes"] = codes;
    nlohmann::ordered_json results = nlohmann::ordered_json::array();
    for (const Outcome& o : outcomes) {
        nlohmann::ordered_json r = {{"kind", kindName(o.kind)},
                                    {"folder", validUtf8(o.folder)},
                                    {"name", validUtf8(o.name)},
                                    {"file", validUtf8(o.file)},
                                    {"ok", o.ok}};
        if (o.kind == Outcome::Kind::Compile) {
            r["entry"] = o.entry;
            r["stage"] = o.stage;
            r["profile"] = o.profile;
            r["origin"] = o.origin;
        }
        if (!o.ok) {
            r["code"] = o.code;
            r["message"] = validUtf8(o.message);
            r["log"] = validUtf8(o.log);
        }
        results.push_back(std::move(r));
    }
    j["results"] = results;
    return j.dump(2) + "\n";
}

} // namespace cgc_scan

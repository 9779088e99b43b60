#include "io/study_section.h"

#include <cmath>
#include <sstream>

#include "common/input_error.h"

namespace kneewear {
namespace {

std::string format(double x) {
    std::ostringstream s;
    s << x;  // six significant digits; nan and inf as such
    return s.str();
}

// "a", "b", "c": the choices a message offers.
std::string quoteChoices(const std::set<std::string>& choices) {
    std::string list;
    for (const std::string& c : choices) list += (list.empty() ? "\"" : ", \"") + c + "\"";
    return list;
}

}  // namespace

using nlohmann::json;

StudySection::StudySection(json table, std::string name, std::string file)
    : m_j(std::move(table)), m_name(std::move(name)), m_file(std::move(file)) {
    if (!m_j.is_null() && !m_j.is_object()) fail("", "is not a table");
}

double StudySection::number(const std::string& key, double fallback, double min, double max) {
    const json* v = find(key);
    if (!v) return fallback;
    if (!v->is_number()) fail(key, "must be a number, not " + std::string(v->type_name()));
    const double x = v->get<double>();
    // format(), not dump(): JSON prints NaN and infinity as null.
    if (!(x >= min && x <= max)) fail(key, "= " + format(x) + " is outside [" + format(min) + ", " + format(max) + "]");
    return x;
}

double StudySection::requiredNumber(const std::string& key, double min, double max, const std::string& why) {
    require(key, why);
    return number(key, 0, min, max);
}

void StudySection::require(const std::string& key, const std::string& why) {
    if (!find(key)) fail(key, "is required " + why);
}

std::string StudySection::requiredText(const std::string& key, const std::set<std::string>& allowed,
                                       const std::string& why) {
    const std::string expected = allowed.empty() ? why : why + " (one of " + quoteChoices(allowed) + ")";
    require(key, expected);
    const std::string s = text(key, "", allowed);
    if (s.empty()) fail(key, "is empty; a value is required " + expected);
    return s;
}

std::vector<double> StudySection::numbers(const std::string& key, double min, double max) {
    const std::vector<std::vector<double>> rows = numberRows(key, min, max, false);
    return rows.empty() ? std::vector<double>{} : rows.front();
}

std::vector<std::vector<double>> StudySection::numberRows(const std::string& key, double min, double max) {
    return numberRows(key, min, max, true);
}

std::vector<std::vector<double>> StudySection::numberRows(const std::string& key, double min, double max,
                                                          bool nested) {
    const json* v = find(key);
    if (!v) return {};
    const char* expected = nested ? "must be an array of arrays of numbers" : "must be an array of numbers";
    if (!v->is_array()) fail(key, expected);
    std::vector<std::vector<double>> rows;
    auto readRow = [&](const json& row, size_t r) {
        if (!row.is_array()) fail(key, expected);
        std::vector<double> out;
        for (size_t i = 0; i < row.size(); ++i) {
            const json& e = row[i];
            const std::string where = nested ? "[" + std::to_string(r) + "][" + std::to_string(i) + "]"
                                             : "[" + std::to_string(i) + "]";
            if (!e.is_number()) fail(key, where + " is " + e.dump() + "; " + expected);
            const double x = e.get<double>();
            if (!(x >= min && x <= max))
                fail(key, where + " = " + e.dump() + " is outside [" + format(min) + ", " + format(max) + "]");
            out.push_back(x);
        }
        rows.push_back(out);
    };
    if (nested)
        for (size_t r = 0; r < v->size(); ++r) readRow((*v)[r], r);
    else
        readRow(*v, 0);
    return rows;
}

int StudySection::integer(const std::string& key, int fallback, int min, int max) {
    const json* v = find(key);
    if (!v) return fallback;
    if (!v->is_number()) fail(key, "must be a whole number, not " + std::string(v->type_name()));
    const double x = v->get<double>();
    if (x != std::floor(x)) fail(key, "= " + v->dump() + " is not a whole number");
    if (!(x >= min && x <= max))
        fail(key, "= " + v->dump() + " is outside [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    return static_cast<int>(x);
}

std::string StudySection::text(const std::string& key, const std::string& fallback, const std::set<std::string>& allowed) {
    const json* v = find(key);
    if (!v) return fallback;
    if (!v->is_string()) fail(key, "must be a string, not " + std::string(v->type_name()));
    const std::string s = v->get<std::string>();
    if (!allowed.empty() && !allowed.count(s)) fail(key, "= \"" + s + "\" is not one of " + quoteChoices(allowed));
    return s;
}

bool StudySection::flag(const std::string& key, bool fallback) {
    const json* v = find(key);
    if (!v) return fallback;
    if (!v->is_boolean()) fail(key, "must be true or false");
    return v->get<bool>();
}

std::vector<std::string> StudySection::texts(const std::string& key) {
    const json* v = find(key);
    if (!v) return {};
    if (!v->is_array()) fail(key, "must be an array of strings");
    std::vector<std::string> out;
    for (const json& e : *v) {
        if (!e.is_string()) fail(key, "must be an array of strings, not holding " + e.dump());
        out.push_back(e.get<std::string>());
    }
    return out;
}

SimTK::Vec3 StudySection::vec3(const std::string& key, const SimTK::Vec3& fallback, double maxAbs) {
    const json* v = find(key);
    if (!v) return fallback;
    if (!v->is_array() || v->size() != 3 || !(*v)[0].is_number() || !(*v)[1].is_number() || !(*v)[2].is_number())
        fail(key, "must be an array of three numbers");
    const SimTK::Vec3 x((*v)[0].get<double>(), (*v)[1].get<double>(), (*v)[2].get<double>());
    for (int i = 0; i < 3; ++i)
        if (!(std::abs(x[i]) <= maxAbs))
            fail(key, "= [" + format(x[0]) + ", " + format(x[1]) + ", " + format(x[2]) + "] has an entry outside [" +
                          format(-maxAbs) + ", " + format(maxAbs) + "]");
    return x;
}

json StudySection::sub(const std::string& key) {
    const json* v = find(key);
    return v ? *v : json();
}

std::string StudySection::path(const std::string& key) const { return m_name.empty() ? key : m_name + "." + key; }

void StudySection::declare(std::initializer_list<const char*> keys) {
    for (const char* k : keys) m_known.insert(k);
}

void StudySection::rejectUnknown() const {
    if (!m_j.is_object()) return;
    for (const auto& [k, v] : m_j.items())
        if (!m_used.count(k)) {
            std::string known;
            for (const std::string& u : m_known) known += (known.empty() ? "" : ", ") + u;
            throw InputError(m_file, "unknown field '" + path(k) + "'",
                             "Known fields here: " + (known.empty() ? std::string("none") : known));
        }
}

const json* StudySection::find(const std::string& key) {
    m_used.insert(key);
    m_known.insert(key);
    if (!m_j.is_object()) return nullptr;
    auto it = m_j.find(key);
    return it == m_j.end() ? nullptr : &*it;
}

void StudySection::fail(const std::string& key, const std::string& what) const {
    throw InputError(m_file, "field '" + path(key) + "' " + what,
                     "The rig's example study lists every field (kneewear rigs)");
}

}  // namespace kneewear

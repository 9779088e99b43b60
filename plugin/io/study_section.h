// Reads the fields of one table of a study file (TOML or JSON, as JSON), so
// every reader - the common sections and each rig's [station] - reports bad
// input the same way: the file, the dotted field name, the value and what
// was expected. Fields never read are reported as unknown by rejectUnknown().
#pragma once

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <limits>
#include <string>
#include <vector>

#include "common/simbody.h"

namespace kneewear {

/// A .toml or .json file as JSON (`what`: "study", "sweep", ... and
/// `example`: a file to copy, both for messages). Throws InputError naming
/// the file (and the line of a TOML syntax error).
nlohmann::json readTableFile(const std::string& file, const std::string& what, const std::string& example);

class StudySection {
public:
    /// `table` is a JSON object or null (an absent table: every field takes
    /// its fallback); `name` is its dotted path ("" for the top level);
    /// `file` names the study in messages. Throws InputError for a non-table.
    StudySection(nlohmann::json table, std::string name, std::string file);

    /// A number in [min, max], or `fallback` when absent.
    double number(const std::string& key, double fallback, double min, double max);
    /// A number in [min, max] that must be given; `why` ends the message ("by law 'table'").
    double requiredNumber(const std::string& key, double min, double max, const std::string& why);
    /// An array of numbers, each in [min, max]; empty when absent.
    std::vector<double> numbers(const std::string& key, double min, double max);
    /// An array of arrays of numbers (rows), each in [min, max]; empty when absent.
    std::vector<std::vector<double>> numberRows(const std::string& key, double min, double max);
    /// A whole number in [min, max] (12, or 12.0; not 12.7), or `fallback` when absent.
    int integer(const std::string& key, int fallback, int min, int max);
    /// A string, one of `allowed` when that is not empty.
    std::string text(const std::string& key, const std::string& fallback, const std::set<std::string>& allowed = {});
    /// A non-empty string that must be given, one of `allowed` when that is
    /// not empty; `why` ends the message ("by path 'table'").
    std::string requiredText(const std::string& key, const std::set<std::string>& allowed, const std::string& why);
    /// Throws InputError naming the field unless it is given (any type).
    void require(const std::string& key, const std::string& why);
    bool flag(const std::string& key, bool fallback);
    /// An array of strings, or empty when absent.
    std::vector<std::string> texts(const std::string& key);
    /// Three finite numbers, each within [-maxAbs, maxAbs].
    SimTK::Vec3 vec3(const std::string& key, const SimTK::Vec3& fallback,
                     double maxAbs = std::numeric_limits<double>::max());
    /// A sub-table (null when absent), to read with its own StudySection.
    nlohmann::json sub(const std::string& key);

    /// The dotted path of field `key` of this table.
    std::string path(const std::string& key) const;
    const std::string& getFile() const { return m_file; }
    /// Adds fields to the list of known ones that rejectUnknown() prints.
    void declare(std::initializer_list<const char*> keys);
    /// Throws InputError for the first field that was never read or declared,
    /// listing the known ones.
    void rejectUnknown() const;

private:
    const nlohmann::json* find(const std::string& key);
    std::vector<std::vector<double>> numberRows(const std::string& key, double min, double max, bool nested);
    [[noreturn]] void fail(const std::string& key, const std::string& what) const;

    nlohmann::json m_j;
    std::string m_name, m_file;
    std::set<std::string> m_used, m_known;
};

}  // namespace kneewear

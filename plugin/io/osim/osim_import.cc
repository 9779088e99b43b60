#include "io/osim/osim_import.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iterator>
#include <fstream>
#include <functional>
#include <cstdio>
#include <iomanip>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "common/input_error.h"
#include "common/message_text.h"
#include "material/foundation_material.h"
#include "common/simbody.h"

#include <toml++/toml.h>

namespace kneewear {
namespace {

namespace fs = std::filesystem;
namespace Xml = SimTK::Xml;

// Every element tagged `tag` below `e`, depth first.
void collect(Xml::Element e, const std::string& tag, std::vector<Xml::Element>& out) {
    for (Xml::element_iterator it = e.element_begin(); it != e.element_end(); ++it) {
        if (it->getElementTag() == tag) out.push_back(*it);
        collect(*it, tag, out);
    }
}

std::string getName(Xml::Element e) { return e.getOptionalAttributeValue("name"); }

// OpenSim models nest a few tens of elements deep; the XML reader recurses
// once per level, so a file nested deeper than this is refused unread.
constexpr int kMaxXmlDepth = 1000;

// The deepest element nesting of an XML text, counted without parsing it:
// tags opened and closed, skipping comments, CDATA, declarations and
// quoted attribute values.
int findXmlDepth(const std::string& xml) {
    int depth = 0, deepest = 0;
    for (size_t i = xml.find('<'); i != std::string::npos; i = xml.find('<', i)) {
        if (xml.compare(i, 4, "<!--") == 0) {
            i = xml.find("-->", i);
            if (i == std::string::npos) break;
            continue;
        }
        if (xml.compare(i, 9, "<![CDATA[") == 0) {
            i = xml.find("]]>", i);
            if (i == std::string::npos) break;
            continue;
        }
        const bool closing = i + 1 < xml.size() && xml[i + 1] == '/';
        const bool other = i + 1 < xml.size() && (xml[i + 1] == '?' || xml[i + 1] == '!');
        char quote = 0;
        size_t j = i + 1;
        for (; j < xml.size(); ++j) {
            if (quote) {
                if (xml[j] == quote) quote = 0;
            } else if (xml[j] == '"' || xml[j] == '\'') {
                quote = xml[j];
            } else if (xml[j] == '>') {
                break;
            }
        }
        if (j >= xml.size()) break;
        if (closing) --depth;
        else if (!other && xml[j - 1] != '/') deepest = std::max(deepest, ++depth);
        i = j;
    }
    return deepest;
}

// A component's name in a path: its name attribute, or a set's own
// ("BodySet" -> "bodyset", as OpenSim names them), or the ground's.
std::string getComponentName(Xml::Element e) {
    const std::string name = getName(e), tag = e.getElementTag();
    if (!name.empty()) return name;
    if (tag == "Ground") return "ground";
    if (tag.size() > 3 && tag.compare(tag.size() - 3, 3, "Set") == 0) {
        std::string lower = tag;
        for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        return lower;
    }
    return "";
}

// The component that owns `e` (its nearest ancestor that is a component:
// lists such as <objects>, <components> and <frames> are not).
std::optional<Xml::Element> findOwner(Xml::Element e) {
    while (e.hasParentElement()) {
        e = e.getParentElement();
        if (!getComponentName(e).empty() || e.getElementTag() == "Model") return e;
    }
    return std::nullopt;
}

// The component named `name` among `e`'s own (directly, or inside its lists).
std::optional<Xml::Element> findOwned(Xml::Element e, const std::string& name, int depth = 0) {
    if (depth > 4) return std::nullopt;
    for (Xml::element_iterator it = e.element_begin(); it != e.element_end(); ++it) {
        const std::string own = getComponentName(*it);
        if (own == name) return *it;
        if (own.empty())
            if (std::optional<Xml::Element> found = findOwned(*it, name, depth + 1)) return found;
    }
    return std::nullopt;
}

// `path` walked as OpenSim 4 does from `holder` (relative) or the model
// (absolute); nullopt when a step finds nothing.
std::optional<Xml::Element> walkPath(const std::string& path, Xml::Element holder) {
    std::optional<Xml::Element> at = holder;
    if (!path.empty() && path[0] == '/') {
        while (at && at->getElementTag() != "Model") at = at->hasParentElement() ? std::optional(at->getParentElement()) : std::nullopt;
    }
    std::stringstream steps(path);
    for (std::string step; at && std::getline(steps, step, '/');) {
        if (step.empty() || step == ".") continue;
        if (step == "ground" && at->getElementTag() == "Model") {
            std::optional<Xml::Element> ground = findOwned(*at, "ground");
            if (!ground) return *at;  // the model's implicit ground
            at = ground;
            continue;
        }
        at = step == ".." ? findOwner(*at) : findOwned(*at, step);
    }
    return at;
}

class OsimModel {
public:
    explicit OsimModel(const std::string& path) : m_path(path) {
        std::error_code ec;
        if (!fs::is_regular_file(path, ec)) throw InputError(path, "is not a readable file", "Name an OpenSim .osim model");
        std::ifstream in(path, std::ios::binary);
        const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (const int depth = findXmlDepth(xml); depth > kMaxXmlDepth)
            throw InputError(path, "nests elements " + std::to_string(depth) + " deep",
                             "An OpenSim model nests at most a few tens; expected at most " + std::to_string(kMaxXmlDepth));
        try {
            m_doc.readFromFile(path);
        } catch (const std::exception& e) {
            throw InputError(path, std::string("is not valid XML: ") + e.what(), "Give an OpenSim 4 .osim model");
        }
        Xml::Element root = m_doc.getRootElement();
        const int version = std::atoi(root.getOptionalAttributeValue("Version", "0").c_str());
        if (root.getElementTag() != "OpenSimDocument" || version < 40000)
            throw InputError(path, "is not an OpenSim 4 model (OpenSimDocument Version " + std::to_string(version) + ")",
                             "Open and save it in OpenSim 4 first");
        m_root = root;
    }

    const std::string& getPath() const { return m_path; }

    std::vector<Xml::Element> findAll(const std::string& tag) {
        std::vector<Xml::Element> out;
        collect(m_root, tag, out);
        return out;
    }

    /// The one element of `tag` named `name`; InputError naming `what` otherwise.
    Xml::Element findNamed(const std::string& tag, const std::string& name, const std::string& what) {
        std::optional<Xml::Element> found;
        for (Xml::Element e : findAll(tag))
            if (getName(e) == name) {
                if (found) fail(what + ": more than one " + tag + " named '" + name + "'", "Give them distinct names");
                found = e;
            }
        if (!found) fail(what + ": no " + tag + " named '" + name + "'", "Check the model");
        return *found;
    }

    std::string text(Xml::Element e, const std::string& tag, const std::string& what) {
        if (!e.hasElement(tag)) fail(what + " has no <" + tag + ">", "Add it to the model");
        std::string v = e.getRequiredElementValue(tag);
        v.erase(0, v.find_first_not_of(" \t\r\n"));
        v.erase(v.find_last_not_of(" \t\r\n") + 1);
        return v;
    }

    std::vector<double> numbers(Xml::Element e, const std::string& tag, size_t count, const std::string& what,
                                const std::vector<double>& fallback = {}) {
        if (!e.hasElement(tag) && !fallback.empty()) return fallback;
        std::istringstream in(text(e, tag, what));
        std::vector<double> v;
        for (double x; in >> x;) v.push_back(x);
        if (v.size() != count || !in.eof())
            fail(what + " <" + tag + "> is '" + text(e, tag, what) + "'",
                 "Expected " + std::to_string(count) + " number" + (count > 1 ? "s" : ""));
        return v;
    }

    SimTK::Vec3 vec3(Xml::Element e, const std::string& tag, const std::string& what, bool required = false) {
        const std::vector<double> v = numbers(e, tag, 3, what, required ? std::vector<double>{} : std::vector<double>{0, 0, 0});
        return {v[0], v[1], v[2]};
    }

    /// The frame a socket of `holder` names by `path` (a body, ground or a
    /// PhysicalOffsetFrame) as (body, X_BF). Paths resolve as OpenSim 4's:
    /// absolute from the model ("/bodyset/femur_r"), or relative to the
    /// socket's owner ("..", "../x", "x"); a path that does not walk (an
    /// older model's loose one) falls back to the component of its last
    /// element's name, `holder`'s own first.
    std::pair<std::string, SimTK::Transform> resolveFrame(const std::string& path, Xml::Element holder,
                                                          const std::string& what, int depth = 0) {
        if (depth > 20) fail(what + ": frame '" + path + "' refers to itself", "Check the model's frames");
        std::optional<Xml::Element> frame = walkPath(path, holder);
        if (!frame) frame = findByLastName(path, holder, what);
        const std::string tag = frame->getElementTag(), name = getComponentName(*frame);
        if (tag == "Body" || tag == "Ground") return {name, SimTK::Transform()};
        if (tag == "Model" && path.substr(path.find_last_of('/') + 1) == "ground") return {"ground", SimTK::Transform()};
        if (tag != "PhysicalOffsetFrame")
            fail(what + ": frame '" + path + "' is a " + tag + ", not a body or a PhysicalOffsetFrame",
                 "Name a body or an offset frame");
        const std::string label = "PhysicalOffsetFrame '" + name + "'";
        const SimTK::Vec3 p = vec3(*frame, "translation", label), a = vec3(*frame, "orientation", label);
        auto [body, X_BP] = resolveFrame(text(*frame, "socket_parent", label), *frame, what, depth + 1);
        return {body, X_BP * makeTransform(a, p)};
    }
    /// The old lookup by a path's last element: `holder`'s own frames first,
    /// then a body or ground, then the model's one PhysicalOffsetFrame of that name.
    Xml::Element findByLastName(const std::string& path, Xml::Element holder, const std::string& what) {
        const std::string name = path.substr(path.find_last_of('/') + 1);
        std::vector<Xml::Element> local;
        collect(holder, "PhysicalOffsetFrame", local);
        for (Xml::Element f : local)
            if (getName(f) == name) return f;
        for (Xml::Element b : findAll("Body"))
            if (getName(b) == name) return b;
        return findNamed("PhysicalOffsetFrame", name, what + " (frame '" + path + "')");
    }

    static SimTK::Transform makeTransform(const SimTK::Vec3& xyzBodyAngles, const SimTK::Vec3& p) {
        return {SimTK::Rotation(SimTK::BodyRotationSequence, xyzBodyAngles[0], SimTK::XAxis, xyzBodyAngles[1],
                                SimTK::YAxis, xyzBodyAngles[2], SimTK::ZAxis),
                p};
    }

    /// A mesh file named in the model: beside it, or in its Geometry/ folder.
    std::string resolveMeshFile(const std::string& file, const std::string& what) {
        const fs::path dir = fs::absolute(m_path).parent_path();
        for (const fs::path& candidate : {dir / file, dir / "Geometry" / file})
            if (fs::exists(candidate)) {
                if (candidate.extension() == ".vtp")
                    fail(what + " names " + candidate.string() + ", a VTK PolyData file kneewear does not read",
                         "Convert it to STL or OBJ (e.g. in ParaView) and name that file");
                const fs::path found = candidate.lexically_normal();
                const std::string up = found.lexically_relative(dir.lexically_normal()).string();
                if (up.empty() || up.rfind("..", 0) == 0 || found.is_absolute() != dir.is_absolute())
                    m_warnings.push_back(what + " names " + found.string() +
                                         ", outside the model's folder: check that this is the mesh you meant");
                return found.string();
            }
        fail(what + " names '" + file + "', found neither beside the model nor in its Geometry/ folder",
             "Put the mesh beside the model");
    }

    [[noreturn]] void fail(const std::string& what, const std::string& expected) const {
        throw InputError(m_path, what, expected);
    }

    /// What the import questions but does not refuse, one line each.
    const std::vector<std::string>& getWarnings() const { return m_warnings; }
    void warn(const std::string& what) { m_warnings.push_back(what); }

private:
    std::vector<std::string> m_warnings;
    std::string m_path;
    Xml::Document m_doc;
    Xml::Element m_root;
};

struct ContactMesh {
    std::string name, body, file;
    SimTK::Transform X_BM;  // mesh file frame in its body
    Xml::Element element;
};

ContactMesh readContactMesh(OsimModel& model, const std::string& socketPath) {
    const std::string name = socketPath.substr(socketPath.find_last_of('/') + 1);
    ContactMesh m;
    m.name = name;
    m.element = model.findNamed("Smith2018ContactMesh", name, "contact mesh");
    const std::string what = "Smith2018ContactMesh '" + name + "'";
    const std::vector<double> scale = model.numbers(m.element, "scale_factors", 3, what, {1, 1, 1});
    if (scale != std::vector<double>{1, 1, 1})
        model.fail(what + " has scale_factors other than 1 1 1", "Scale the mesh files themselves");
    auto [body, X_BF] = model.resolveFrame(model.text(m.element, "socket_frame", what), m.element, what);
    m.body = body;
    m.X_BM = X_BF * OsimModel::makeTransform(model.vec3(m.element, "orientation", what), model.vec3(m.element, "location", what));
    m.file = model.resolveMeshFile(model.text(m.element, "mesh_file", what), what + " <mesh_file>");
    return m;
}

std::string formatVec3(const SimTK::Vec3& v) {
    std::ostringstream s;
    s << std::setprecision(17) << '[' << v[0] << ", " << v[1] << ", " << v[2] << ']';
    return s.str();
}

// `file_frame` table: the file frame M seen from C, as origin_mm and rotation_deg.
std::string formatPlacement(const SimTK::Transform& X_CM) {
    const SimTK::Vec3 angles = X_CM.R().convertRotationToBodyFixedXYZ() * (180 / SimTK::Pi);
    const SimTK::Vec3 origin = (~X_CM).p() * 1e3;  // the file's point at C's origin
    return "{ unit = \"m\", rotation_deg = " + formatVec3(angles) + ", origin_mm = " + formatVec3(origin) + " }";
}

bool isControl(char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }

// A TOML basic string: quotes, backslashes and control characters escaped,
// so no model text can end the string or the line.
std::string quote(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (isControl(c)) {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\u%04X", static_cast<unsigned char>(c));
            out += escaped;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

// Model text for a comment, which ends at a line break: control characters
// become '?', so a name cannot start a line of its own.
std::string comment(const std::string& s) {
    std::string out = s;
    for (char& c : out)
        if (isControl(c)) c = '?';
    return out;
}

// A name the study will carry: refused if it holds control characters
// (a line break in a name is an attempt to write study lines of its own).
const std::string& checkName(const OsimModel& model, const std::string& what, const std::string& name) {
    for (char c : name)
        if (isControl(c))
            model.fail(what + " has a name with a control character (" + quote(name) + ")",
                       "Names are plain text: remove line breaks, tabs and other control characters");
    return name;
}

// The written study read back: it must be TOML whose top level is exactly
// what the importer writes, so no model text added a field or a table.
void checkWrittenStudy(const std::string& text, const std::string& studyPath) {
    toml::table parsed;
    try {
        parsed = toml::parse(text);
    } catch (const toml::parse_error& e) {
        throw std::logic_error("import osim: the study for " + studyPath + " is not TOML: " + std::string(e.description()));
    }
    std::set<std::string> keys;
    for (const auto& [k, v] : parsed) keys.insert(std::string(k.str()));
    if (keys != std::set<std::string>{"rig", "implant", "material", "waveforms"})
        throw std::logic_error("import osim: the study for " + studyPath + " has unexpected top-level fields");
}

// The contact force to import: the one named, or the model's only one.
Xml::Element findContactForce(OsimModel& model, const std::string& name) {
    std::vector<Xml::Element> forces = model.findAll("Smith2018ArticularContactForce");
    std::string names;
    for (Xml::Element f : forces) names += (names.empty() ? "" : ", ") + getName(f);
    if (forces.empty()) model.fail("has no Smith2018ArticularContactForce", "Import a model with OpenSim JAM articular contact");
    std::optional<Xml::Element> force;
    if (name.empty() && forces.size() > 1)
        model.fail("has " + std::to_string(forces.size()) + " Smith2018ArticularContactForce (" + names + ")",
                   "Choose one with --contact NAME");
    for (Xml::Element f : forces)
        if (name.empty() || getName(f) == name) force = f;
    if (!force) model.fail("has no Smith2018ArticularContactForce named '" + name + "' (it has " + names + ")",
                           "Name one of those with --contact");
    return *force;
}

// The knee joint between the contact meshes' bodies: its frames in the
// parent and child bodies and its flexion axis in J.
struct KneeJoint {
    Xml::Element element;
    SimTK::Transform X_PJ, X_CJc;  ///< joint parent frame in the parent body, child frame in the child body
    SimTK::UnitVec3 axisInJ{0, 0, 1};
    SimTK::Transform X_JJc;        ///< the child frame in the parent's at the default coordinates, flexion zero
    std::string defaults;          ///< what of the default coordinates was applied, for the study's comments
};

// A CustomJoint's TransformAxis value at its coordinate's default value:
// LinearFunction (slope, intercept) or Constant; others are refused.
double evaluateTransformAxis(OsimModel& model, Xml::Element joint, Xml::Element axis, const std::string& what) {
    std::string coordinate;
    if (axis.hasElement("coordinates")) {
        std::istringstream names(axis.getRequiredElementValue("coordinates"));
        names >> coordinate;
    }
    double q = 0;
    if (!coordinate.empty()) {
        std::vector<Xml::Element> coordinates;
        collect(joint, "Coordinate", coordinates);
        const auto found = std::find_if(coordinates.begin(), coordinates.end(),
                                        [&](Xml::Element e) { return getName(e) == coordinate; });
        if (found == coordinates.end())
            model.fail(what + " names coordinate '" + comment(coordinate) + "', which the joint does not have",
                       "Check the joint's <coordinates>");
        q = model.numbers(*found, "default_value", 1, what + " coordinate '" + comment(coordinate) + "'", {0.0})[0];
    }
    for (Xml::element_iterator f = axis.element_begin(); f != axis.element_end(); ++f) {
        const std::string type = f->getElementTag();
        if (type == "LinearFunction") {
            const std::vector<double> k = model.numbers(*f, "coefficients", 2, what + " LinearFunction");
            return k[0] * q + k[1];
        }
        if (type == "Constant") return model.numbers(*f, "value", 1, what + " Constant")[0];
        if (type.find("Function") != std::string::npos || type == "SimmSpline" || type == "NaturalCubicSpline" ||
            type == "GCVSpline" || type == "PiecewiseLinearFunction")
            model.fail(what + " is a " + type + " of its coordinate",
                       "kneewear reads a knee joint's LinearFunction and Constant axes; give the axis one of those");
    }
    return q;  // no function: the coordinate itself
}

// The child frame in the parent frame at the joint's default coordinates,
// flexion (rotation1) held at zero: the machine drives it. OpenSim's
// CustomJoint turns about rotation1-3 in sequence, each about its axis in
// the frame the ones before have turned, and translates along
// translation1-3 in the parent frame.
SimTK::Transform calcDefaultJointPose(OsimModel& model, Xml::Element joint, const std::vector<Xml::Element>& axes,
                                      const std::string& what, std::string& applied) {
    SimTK::Rotation R;
    SimTK::Vec3 p(0);
    std::ostringstream said;
    for (Xml::Element axis : axes) {
        const std::string name = getName(axis), axisWhat = what + " TransformAxis '" + comment(name) + "'";
        const SimTK::UnitVec3 direction(model.vec3(axis, "axis", axisWhat, true));
        const double value = evaluateTransformAxis(model, joint, axis, axisWhat);
        if (value == 0) continue;
        if (name == "rotation1") {
            said << " " << name << " (flexion) " << value * 180 / SimTK::Pi << " deg not applied;";
        } else if (name.rfind("rotation", 0) == 0) {
            R = R * SimTK::Rotation(value, direction);
            said << " " << name << " " << value * 180 / SimTK::Pi << " deg;";
        } else if (name.rfind("translation", 0) == 0) {
            p += value * SimTK::Vec3(direction);
            said << " " << name << " " << value * 1e3 << " mm;";
        }
    }
    applied = said.str();
    return {R, p};
}

// The joint between the two meshes' bodies; its parent side is femoral
// (a and b are swapped so that a is).
KneeJoint findKneeJoint(OsimModel& model, ContactMesh& a, ContactMesh& b) {
    std::optional<KneeJoint> joint;
    std::string unresolved;  // the first joint whose frames did not resolve
    for (const char* type : {"PinJoint", "CustomJoint"})
        for (Xml::Element j : model.findAll(type)) {
            const std::string what = std::string(type) + " '" + getName(j) + "'";
            if (!j.hasElement("socket_parent_frame") || !j.hasElement("socket_child_frame")) continue;
            // Only the joint between the meshes' bodies matters: a full-body
            // model's other joints (ground-pelvis, ...) need not resolve.
            std::pair<std::string, SimTK::Transform> parentFrame, childFrame;
            try {
                parentFrame = model.resolveFrame(model.text(j, "socket_parent_frame", what), j, what);
                childFrame = model.resolveFrame(model.text(j, "socket_child_frame", what), j, what);
            } catch (const InputError& e) {
                if (unresolved.empty()) unresolved = e.what();
                continue;
            }
            auto& [parent, X_P] = parentFrame;
            auto& [child, X_C] = childFrame;
            if (!((parent == a.body && child == b.body) || (parent == b.body && child == a.body))) continue;
            if (parent == b.body) std::swap(a, b);
            joint = KneeJoint{j, X_P, X_C, SimTK::UnitVec3(0, 0, 1), SimTK::Transform(), ""};
            if (std::string(type) == "CustomJoint") {
                std::vector<Xml::Element> axes;
                collect(j, "TransformAxis", axes);
                if (axes.empty() || getName(axes.front()) != "rotation1")
                    model.fail(what + " has no TransformAxis 'rotation1' (its flexion axis)", "Check the joint");
                joint->axisInJ = SimTK::UnitVec3(model.vec3(axes.front(), "axis", what + " rotation1", true));
                joint->X_JJc = calcDefaultJointPose(model, j, axes, what, joint->defaults);
            }
        }
    if (!joint)
        model.fail("has no PinJoint or CustomJoint between bodies '" + a.body + "' and '" + b.body + "' (of contact meshes '" +
                       a.name + "' and '" + b.name + "')",
                   "Connect the two contact meshes' bodies by the knee joint" +
                       (unresolved.empty() ? std::string() : " (a joint's frames did not resolve: " + unresolved + ")"));
    return *joint;
}

// The insert's layer thickness: variable (its backing mesh and bounds) or
// one value.
void writeThickness(OsimModel& model, const ContactMesh& insert,
                    const std::function<std::string(const std::string&)>& relative, std::ostream& t) {
    const std::string insertWhat = "Smith2018ContactMesh '" + insert.name + "'";
    Xml::Element ins = insert.element;
    const bool variable = ins.hasElement("use_variable_thickness") &&
                          model.text(ins, "use_variable_thickness", insertWhat) == "true";
    if (variable) {
        t << "backing = " << quote(relative(model.resolveMeshFile(model.text(ins, "mesh_back_file", insertWhat),
                                                                  insertWhat + " <mesh_back_file>")))
          << "\n";
        if (ins.hasElement("min_thickness"))
            t << "min_thickness_mm = " << model.numbers(ins, "min_thickness", 1, insertWhat)[0] * 1e3 << "\n";
        if (ins.hasElement("max_thickness"))
            t << "max_thickness_mm = " << model.numbers(ins, "max_thickness", 1, insertWhat)[0] * 1e3 << "\n";
    } else {
        t << "thickness_mm = " << model.numbers(ins, "thickness", 1, insertWhat, {0.005})[0] * 1e3
          << (ins.hasElement("thickness") ? "   # the model's <thickness>\n"
                                          : "   # none in the model: OpenSim JAM's default, 5 mm\n");
    }
}

// [material]: the insert mesh's linear law, questioned when its modulus is
// outside UHMWPE's.
void writeMaterial(OsimModel& model, const ContactMesh& insert, std::ostream& t) {
    const std::string insertWhat = "Smith2018ContactMesh '" + insert.name + "'";
    Xml::Element ins = insert.element;
    const double E = model.numbers(ins, "elastic_modulus", 1, insertWhat, {1e6})[0];
    const double nu = model.numbers(ins, "poissons_ratio", 1, insertWhat, {0.5})[0];
    if (!(E > 0) || !(nu >= 0 && nu < 0.5))
        model.fail(insertWhat + " has elastic_modulus " + std::to_string(E) + " Pa, poissons_ratio " + std::to_string(nu),
                   "Expected E > 0 and 0 <= nu < 0.5 (the elastic foundation's (1 - 2 nu) factor is 0 at 0.5)");
    t << "\n[material]\nmodel = \"linear\"\n";
    if (!isPlausibleUhmwpeModulus(E)) {
        const std::string judgement = insertWhat + " has elastic_modulus " + formatForMessage(E * 1e-6) +
                                      " MPa, outside UHMWPE's " + formatForMessage(kMinUhmwpeModulus * 1e-6) + " to " +
                                      formatForMessage(kMaxUhmwpeModulus * 1e-6) +
                                      " MPa (463 MPa in the method): check it before trusting the prediction";
        t << "# kneewear: " << comment(judgement) << "\n";
        model.warn(judgement);
    }
    t << "youngs_modulus_MPa = " << E * 1e-6 << "   # " << comment(insert.name)
      << " elastic_modulus\npoissons_ratio = " << nu << "\n";

}

}  // namespace

std::string importOsimModel(const std::string& modelPath, const std::string& studyPath, const OsimImportOptions& options) {
    OsimModel model(modelPath);

    const Xml::Element force = findContactForce(model, options.contactForce);
    const std::string forceWhat = "Smith2018ArticularContactForce '" + comment(getName(force)) + "'";
    checkName(model, forceWhat, getName(force));
    ContactMesh a = readContactMesh(model, model.text(force, "socket_casting_mesh", forceWhat));
    ContactMesh b = readContactMesh(model, model.text(force, "socket_target_mesh", forceWhat));

    const KneeJoint joint = findKneeJoint(model, a, b);
    const ContactMesh& femoral = a;
    const ContactMesh& insert = b;

    std::string side = options.side;
    const std::string jointName = checkName(model, "joint '" + comment(getName(joint.element)) + "'", getName(joint.element));
    for (const ContactMesh* m : {&femoral, &insert}) {
        checkName(model, "Smith2018ContactMesh '" + comment(m->name) + "'", m->name);
        checkName(model, "body '" + comment(m->body) + "'", m->body);
    }
    if (side.empty() && jointName.size() > 2 && jointName.compare(jointName.size() - 2, 2, "_r") == 0) side = "right";
    if (side.empty() && jointName.size() > 2 && jointName.compare(jointName.size() - 2, 2, "_l") == 0) side = "left";
    if (side != "left" && side != "right")
        model.fail("joint '" + jointName + "' does not say its side (no _l or _r suffix)", "Give --side left or --side right");

    // OpenSim's axes (x anterior, y superior, z right) into kneewear's.
    const SimTK::Rotation R_CJ(SimTK::Mat33(1, 0, 0, 0, 0, -1, 0, 1, 0), true);
    const SimTK::Transform X_CMfemoral = SimTK::Transform(R_CJ) * ~joint.X_PJ * femoral.X_BM;
    const SimTK::Transform X_CMinsert = SimTK::Transform(R_CJ) * joint.X_JJc * ~joint.X_CJc * insert.X_BM;
    const SimTK::Transform X_MJ = ~(~joint.X_PJ * femoral.X_BM);  // J in the femoral file frame

    const fs::path studyDir = fs::absolute(studyPath).parent_path();
    auto relative = [&](const std::string& p) { return fs::relative(p, studyDir).string(); };
    std::ostringstream t;
    t << std::setprecision(17);
    t << "# kneewear study imported from " << comment(fs::absolute(modelPath).lexically_normal().string()) << "\n"
      << "# by `kneewear import osim`: contact " << comment(getName(force)) << ", joint " << comment(jointName) << " ("
      << comment(joint.element.getElementTag())
      << ").\n# Meshes in their files' frames, placed into kneewear's component frames (x anterior, y to the\n"
      << "# patient's left, z superior) from OpenSim's (x anterior, y superior, z right); both frames sit\n"
      << "# at the joint's origin, the femoral one on its flexion axis; the insert where the joint's\n"
      << "# default coordinates put it (" << (joint.defaults.empty() ? std::string(" all zero;") : comment(joint.defaults))
      << " translations in the joint's parent frame), the femur seated on it. kneewear check THIS_FILE\n"
      << "# reports how the insert sits on the machine (its tilt, the tibial axes' height) and warns\n"
      << "# of what a simulator would not have, such as the model's surgical alignment.\n"
      << "rig = " << quote(options.rig) << "\n\n[implant]\n"
      << "femoral = " << quote(relative(femoral.file)) << "   # " << comment(femoral.name) << " on body "
      << comment(femoral.body) << "\n"
      << "insert = " << quote(relative(insert.file)) << "   # " << comment(insert.name) << " on body "
      << comment(insert.body) << "\n"
      << "unit = \"m\"\nside = " << quote(side) << "\n"
      << "femoral_frame = " << formatPlacement(X_CMfemoral) << "\n"
      << "insert_frame = " << formatPlacement(X_CMinsert) << "\n"
      << "flexion_axis = { point_mm = " << formatVec3(X_MJ.p() * 1e3)
      << ", direction = " << formatVec3(SimTK::Vec3(X_MJ.R() * joint.axisInJ)) << " }   # the joint's, in the femoral file\n"
      << "femoral_pose = { seat = true }   # the femur just touching the insert at the zero pose\n"
      << "insert_pose = { translation_mm = [0.0, 0.0, 0.0] }\n";
    writeThickness(model, insert, relative, t);
    if (options.waveforms.empty())
        throw std::invalid_argument("importOsimModel: no waveform file; expected the rig's or the user's");
    const std::string waveforms = fs::absolute(options.waveforms).lexically_normal().string();
    writeMaterial(model, insert, t);
    t << "\n[waveforms]\nfile = " << quote(relative(waveforms)) << "\n";

    checkWrittenStudy(t.str(), studyPath);
    std::ofstream out(studyPath);
    out << t.str();
    if (!out) throw InputError(studyPath, "cannot be written", "Check the folder");
    std::string summary = "imported " + comment(femoral.name) + " (femoral) and " + comment(insert.name) +
                          " (insert) about joint " + comment(jointName) + " into " + studyPath;
    for (const std::string& w : model.getWarnings()) summary += "\nwarning: " + w;
    return summary;
}

}  // namespace kneewear

#include "core/model/hand_urdf.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <fmt/format.h>
#include <mutex>
#include <set>

namespace dexplan::detail {

namespace {

/// Collects what urdfdom logs while one parse runs (it reports most problems only by logging).
class CapturingHandler : public console_bridge::OutputHandler {
public:
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override
    {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
            errors.push_back(text);
        else if (level == console_bridge::CONSOLE_BRIDGE_LOG_WARN)
            warnings.push_back(text);
    }
    std::vector<std::string> errors;
    std::vector<std::string> warnings;
};

// console_bridge has one global handler: parses are serialised so that messages are not mixed.
std::mutex& parseMutex()
{
    static std::mutex m;
    return m;
}

std::string inQuotes(const std::string& s)
{
    return "'" + s + "'";
}

std::string join(const std::vector<std::string>& parts, const std::string& sep)
{
    std::string out;
    for (const std::string& p : parts)
        out += (out.empty() ? "" : sep) + p;
    return out;
}

/// The character at text[at] for a message: quoted if printable ASCII, else its byte value;
/// what a file starting with it probably is.
std::string firstCharacter(const std::string& text, std::size_t at)
{
    const auto c = static_cast<unsigned char>(text[at]);
    if (c < 0x20 || c >= 0x7F)
        return fmt::format("the byte 0x{:02X} (a binary file?)", c);
    std::string found = "'" + std::string(1, static_cast<char>(c)) + "'";
    if (c == '{' || c == '[')
        found += " (a JSON file?)";
    return found;
}

void indexElements(const TiXmlElement* robot, UrdfDocument& doc)
{
    for (const TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const char* name = e->Attribute("name");
        if (!name)
            continue;
        const std::string tag = e->ValueStr();
        if (tag == "link") {
            doc.linkLines.emplace(name, e->Row());
            doc.linkOrder.emplace_back(name);
        } else if (tag == "joint") {
            doc.jointLines.emplace(name, e->Row());
        }
    }
}

} // namespace

std::string linkPlace(const UrdfDocument& doc, const std::string& link)
{
    const auto it = doc.linkLines.find(link);
    return "link " + inQuotes(link) + (it == doc.linkLines.end() ? "" : " (line " + std::to_string(it->second) + ")");
}

std::string jointPlace(const UrdfDocument& doc, const std::string& joint)
{
    const auto it = doc.jointLines.find(joint);
    return "joint " + inQuotes(joint) + (it == doc.jointLines.end() ? "" : " (line " + std::to_string(it->second) + ")");
}

Expected<UrdfDocument> parseUrdf(const std::string& text, const std::string& file)
{
    UrdfDocument doc;

    // tinyxml takes text that does not start with '<' for an empty document ("Error document
    // empty" at line 0, column 0): say what the file is instead.
    std::size_t start = text.starts_with("\xEF\xBB\xBF") ? 3 : 0;
    start = text.find_first_not_of(" \t\r\n", start);
    if (start == std::string::npos)
        return fail(file, "", text.empty() ? "the URDF file is empty; expected XML with a <robot> element"
                                           : "the URDF file holds only white space; expected XML with a <robot> element");
    if (text[start] != '<')
        return fail(file, textPosition(text, start),
                    "not XML, so not a URDF: expected '<' (a URDF is XML with a <robot> element), found "
                        + firstCharacter(text, start));

    // tinyxml first: it says where malformed XML breaks, which urdfdom does not pass on.
    TiXmlDocument xml;
    xml.Parse(text.c_str());
    if (xml.Error())
        return fail(file,
                    xml.ErrorRow() > 0 ? "line " + std::to_string(xml.ErrorRow()) + ", column " + std::to_string(xml.ErrorCol())
                                       : std::string(),
                    std::string("malformed XML: ") + xml.ErrorDesc());
    const TiXmlElement* robot = xml.FirstChildElement("robot");
    if (!robot)
        return fail(file, "", "not a URDF: expected a <robot> element at the top level");
    indexElements(robot, doc);

    // Joints must name links that exist (urdfdom says so without saying where).
    {
        std::set<std::string> links(doc.linkOrder.begin(), doc.linkOrder.end());
        for (const TiXmlElement* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
            const char* jointName = e->Attribute("name");
            if (!jointName)
                continue;
            for (const char* role : {"parent", "child"}) {
                const TiXmlElement* r = e->FirstChildElement(role);
                const char* link = r ? r->Attribute("link") : nullptr;
                if (link && !links.contains(link))
                    return fail(file, jointPlace(doc, jointName),
                                std::string(role) + " link " + inQuotes(link) + " is not defined (no <link name=\"" + link
                                    + "\"> in the URDF)");
            }
        }
    }

    // A link that is the child of two joints is a loop or a second parent; urdfdom keeps the last one silently.
    {
        std::map<std::string, std::string> parentJoint;
        for (const TiXmlElement* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
            const TiXmlElement* child = e->FirstChildElement("child");
            const char* jointName = e->Attribute("name");
            const char* childLink = child ? child->Attribute("link") : nullptr;
            if (!jointName || !childLink)
                continue; // urdfdom reports these below
            const auto [it, inserted] = parentJoint.emplace(childLink, jointName);
            if (!inserted)
                return fail(file, jointPlace(doc, jointName),
                            "link " + inQuotes(childLink) + " is already the child of joint " + inQuotes(it->second)
                                + ": a URDF must be a tree (this closes a loop or gives the link a second parent)");
        }
    }

    CapturingHandler handler;
    {
        const std::lock_guard lock(parseMutex());
        console_bridge::useOutputHandler(&handler);
        doc.model = urdf::parseURDF(text);
        console_bridge::restorePreviousOutputHandler();
    }
    for (const std::string& w : handler.warnings)
        if (std::find(doc.warnings.begin(), doc.warnings.end(), w) == doc.warnings.end())
            doc.warnings.push_back(w);
    if (!doc.model || !handler.errors.empty()) {
        std::string why = handler.errors.empty() ? std::string("the URDF parser rejected the file")
                                                 : join(handler.errors, "; ");
        if (why.find("No root link") != std::string::npos)
            why += " (every link has a parent: the joints form a loop)";
        return fail(file, "", "invalid URDF: " + why);
    }
    if (!doc.model->getRoot())
        return fail(file, "", "invalid URDF: no root link");
    return doc;
}

Expected<std::filesystem::path> resolveMeshUri(const std::string& uri, const std::filesystem::path& urdfDir,
                                               std::span<const std::filesystem::path> packagePaths)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    constexpr std::string_view kFile = "file://";
    constexpr std::string_view kPackage = "package://";
    if (uri.starts_with(kFile)) {
        const fs::path p(uri.substr(kFile.size()));
        return p.is_absolute() ? p.lexically_normal() : (urdfDir / p).lexically_normal();
    }
    if (!uri.starts_with(kPackage)) {
        if (uri.find("://") != std::string::npos)
            return fail("", "", "unsupported URI scheme in " + inQuotes(uri) + " (expected a path, file:// or package://)");
        const fs::path p(uri);
        return p.is_absolute() ? p.lexically_normal() : (urdfDir / p).lexically_normal();
    }
    const std::string rest = uri.substr(kPackage.size());
    const std::size_t slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    const fs::path inside = slash == std::string::npos ? fs::path() : fs::path(rest.substr(slash + 1));
    if (package.empty())
        return fail("", "", "package:// URI without a package name: " + inQuotes(uri));

    const fs::path start = fs::absolute(urdfDir, ec).lexically_normal();
    std::vector<fs::path> upward;
    for (fs::path d = start;; d = d.parent_path()) {
        upward.push_back(d);
        if (d == d.parent_path() || d.empty())
            break;
    }
    // 1. A folder PKG holding package.xml, going up from the URDF.
    for (const fs::path& d : upward) {
        if (d.filename() == package && fs::is_regular_file(d / "package.xml", ec))
            return (d / inside).lexically_normal();
        if (fs::is_regular_file(d / package / "package.xml", ec))
            return (d / package / inside).lexically_normal();
    }
    // 2. The extra search paths.
    for (const fs::path& p : packagePaths) {
        if (p.filename() == package && fs::is_directory(p, ec))
            return (p / inside).lexically_normal();
        if (fs::is_directory(p / package, ec))
            return (p / package / inside).lexically_normal();
    }
    // 3. Any folder named PKG, going up.
    for (const fs::path& d : upward) {
        if (d.filename() == package)
            return (d / inside).lexically_normal();
        if (fs::is_directory(d / package, ec))
            return (d / package / inside).lexically_normal();
    }
    std::string searched = "upward from " + start.string();
    for (const fs::path& p : packagePaths)
        searched += ", " + p.string();
    return fail("", "", "package " + inQuotes(package) + " of " + inQuotes(uri) + " not found (searched " + searched
                            + "; add its parent folder to package_paths)");
}

} // namespace dexplan::detail

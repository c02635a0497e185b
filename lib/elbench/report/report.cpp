#include "elbench/report/report.hpp"

#include "elbench/report/html.hpp"
#include "elbench/report/report_inputs.hpp"
#include "elbench/report/report_sections.hpp"

namespace elbench::report {

std::string make_report(const std::vector<std::string>& paths, const std::string& title, const std::string& command) {
  std::vector<Input> inputs;
  for (const std::string& p : paths) inputs.push_back(read_input(p));
  std::vector<ReadFile> files;
  for (const Input& in : inputs) files.insert(files.end(), in.files.begin(), in.files.end());

  Html body, contents;
  std::string heading = title;
  contents << "<nav aria-label=\"contents\"><ul>";
  for (const Input& in : inputs) {
    const char* kinds[] = {"run", "sweep", "tune", "suite"};
    const std::string kind = kinds[static_cast<int>(in.kind)];
    const char* key = in.kind == InputKind::suite ? "suite" : "scenario";
    const bool named = in.summary.contains(key) && in.summary[key].is_string();  // an edited summary may say anything
    const std::string name = named ? in.summary[key].get<std::string>() : "?";
    if (title.empty() && heading.find(": " + name) == std::string::npos && heading.find(", " + name) == std::string::npos) {
      heading += (heading.empty() ? "elbench report: " : ", ") + name;
    }
    try {
      switch (in.kind) {
        case InputKind::run: body << run_section(in, files); break;
        case InputKind::sweep: body << sweep_section(in, files); break;
        case InputKind::tune: body << tune_section(in, files); break;
        case InputKind::suite: body << suite_section(in); break;
      }
    } catch (const nlohmann::json::exception& e) {  // a value of the wrong kind: edited, or another tool's
      throw InputError(in.path + ": not a " + kind + " summary as elbench writes it (" + e.what() + ")");
    } catch (const InputError& e) {  // a bound of the page (html.hpp), or a file the section read
      const std::string what = e.what();
      throw InputError(what.rfind(in.path, 0) == 0 ? what : in.path + ": " + what);
    }
    contents << "<li>" << kind << ": " << name << " (" << in.path << ")</li>";
  }
  contents << "<li>provenance</li></ul></nav>\n";
  body << provenance_section(inputs, files, command);
  contents << std::move(body).done();
  return page(heading, std::move(contents).done());
}

}  // namespace elbench::report

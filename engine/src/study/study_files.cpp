#include "deltaseek/reports.h"
#include "deltaseek/study_report.h"

namespace deltaseek {

FileSet study_files(const Provenance& provenance, const StudyResult& study,
                    const SceneBundle& bundle, const Robot& robot) {
    FileSet files;
    files.emplace_back("study.json", study_json(provenance, study, bundle, robot));
    files.emplace_back("study.csv", study_csv(study, bundle, robot));
    files.emplace_back("study.md", study_markdown(provenance, study, bundle, robot));
    files.emplace_back("index.html", study_html(provenance, study, bundle, robot));
    for (Figure& figure : study_figures(study, bundle, robot)) {
        files.emplace_back(figure.file_name, std::move(figure.svg));
    }
    return files;
}

}  // namespace deltaseek

#include "deltaseek/reports.h"

namespace deltaseek {

FileSet study_files(const StudyResult& study, const SceneBundle& bundle, const Robot& robot) {
    FileSet files;
    files.emplace_back("study.json", study_json(study, bundle, robot));
    return files;
}

}  // namespace deltaseek

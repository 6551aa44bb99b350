#include "PyScenario.h"

#include <stdexcept>

#include "io/ScenarioIo.h"

namespace sa::py {

std::string scenarioJson(const std::string& spec) {
    try {
        const io::ScenarioFile file = io::loadScenario(QString::fromStdString(spec));
        return io::scenarioToJson(file.scenario, file.description).toStdString();
    } catch (const io::ScenarioError& e) {
        throw std::invalid_argument(e.what());
    }
}

Scenario readScenario(const std::string& json, const std::string& origin) {
    try {
        return io::parseScenario(QByteArray::fromStdString(json), QString::fromStdString(origin))
            .scenario;
    } catch (const io::ScenarioError& e) {
        throw std::invalid_argument(e.what());
    }
}

}  // namespace sa::py

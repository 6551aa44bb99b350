// The worker's command queue on its own: commands come out in the order pushed, settings
// posted one after another merge (the latest wins per run), and nothing else is merged
// or moved past them.
#include <QTest>
#include <optional>
#include <variant>
#include <vector>

#include "worker/WorkerCommands.h"

using namespace sa;
using namespace sa::ui;

namespace {

Scenario withK1(double k1) {
    Scenario s;
    s.control.nftsmc.k1 = k1;
    return s;
}

// Which command each is, by its place in WorkerCommand.
std::vector<std::size_t> kinds(const std::vector<WorkerCommand>& commands) {
    std::vector<std::size_t> out;
    for (const WorkerCommand& c : commands) out.push_back(c.index());
    return out;
}

template <class C>
constexpr std::size_t kindOf() {
    return WorkerCommand(C{}).index();
}

// The runs and k1 of a settings command.
std::vector<std::pair<std::optional<int>, double>> settingsOf(const WorkerCommand& c) {
    std::vector<std::pair<std::optional<int>, double>> out;
    for (const auto& f : std::get<command::ApplySettings>(c).runs)
        out.emplace_back(f.run, f.settings.control.nftsmc.k1);
    return out;
}

using RunK1 = std::vector<std::pair<std::optional<int>, double>>;

}  // namespace

class TestWorkerCommands : public QObject {
    Q_OBJECT
  private slots:
    void commandsComeOutInTheOrderPushed() {
        WorkerCommands q;
        q.push(command::Reset{});
        q.push(command::SetRunning{true});
        q.push(command::Step{});
        q.push(command::AddRun{withK1(2.0), "b"});
        q.push(command::SetSpeed{2.0});
        q.push(command::RemoveRun{3});
        q.push(command::Reset{});
        q.push(command::SetStopTime{1.5});
        const std::vector<WorkerCommand> got = q.take();
        const std::vector<std::size_t> want = {
            kindOf<command::Reset>(),  kindOf<command::SetRunning>(), kindOf<command::Step>(),
            kindOf<command::AddRun>(), kindOf<command::SetSpeed>(),   kindOf<command::RemoveRun>(),
            kindOf<command::Reset>(),  kindOf<command::SetStopTime>()};
        QCOMPARE(kinds(got), want);
        QCOMPARE(std::get<command::RemoveRun>(got[5]).id, 3);
        QCOMPARE(std::get<command::SetStopTime>(got[7]).t, 1.5);
        QVERIFY(!q.pending());
        QVERIFY(q.take().empty());
    }

    void consecutiveSettingsMerge() {
        WorkerCommands q;
        QCOMPARE(q.post(1, withK1(1.0)).generation, quint64(1));
        QCOMPARE(q.post(2, withK1(2.0)).generation, quint64(2));
        QCOMPARE(q.post(1, withK1(3.0)).generation, quint64(3));
        const std::vector<WorkerCommand> got = q.take();
        QCOMPARE(got.size(), std::size_t(1));
        QCOMPARE(settingsOf(got[0]), (RunK1{{2, 2.0}, {1, 3.0}}));
        QCOMPARE(std::get<command::ApplySettings>(got[0]).generation, quint64(3));
        // The count goes on after a take.
        QCOMPARE(q.post(1, withK1(4.0)).generation, quint64(4));
    }

    // However many are posted, one scenario per run waits.
    void aFloodOfSettingsHoldsOnePerRun() {
        WorkerCommands q;
        for (int i = 1; i <= 10'000; ++i) q.post(1, withK1(1.0 + 1e-4 * i));
        const std::vector<WorkerCommand> got = q.take();
        QCOMPARE(got.size(), std::size_t(1));
        QCOMPARE(settingsOf(got[0]), (RunK1{{1, 1.0 + 1e-4 * 10'000}}));
        QCOMPARE(std::get<command::ApplySettings>(got[0]).generation, quint64(10'000));
    }

    // Settings, Reset, settings: the reset runs between them, under the first settings
    // only; the second are not merged into the first, nor moved before the reset.
    void aResetBetweenTwoSettingsKeepsItsPlace() {
        WorkerCommands q;
        q.post(1, withK1(1.0));
        q.push(command::Reset{});
        q.post(1, withK1(2.0));
        q.push(command::SetRunning{true});
        q.post(1, withK1(3.0));
        const std::vector<WorkerCommand> got = q.take();
        const std::vector<std::size_t> want = {
            kindOf<command::ApplySettings>(), kindOf<command::Reset>(),
            kindOf<command::ApplySettings>(), kindOf<command::SetRunning>(),
            kindOf<command::ApplySettings>()};
        QCOMPARE(kinds(got), want);
        QCOMPARE(settingsOf(got[0]), (RunK1{{1, 1.0}}));
        QCOMPARE(settingsOf(got[2]), (RunK1{{1, 2.0}}));
        QCOMPARE(settingsOf(got[4]), (RunK1{{1, 3.0}}));
        QCOMPARE(std::get<command::ApplySettings>(got[0]).generation, quint64(1));
        QCOMPARE(std::get<command::ApplySettings>(got[2]).generation, quint64(2));
    }

    // The set's first run may also be addressed by its id: of the two, the one posted
    // last is applied last.
    void theLatestPostForARunIsAppliedLast() {
        WorkerCommands q;
        q.post(std::nullopt, withK1(1.0));
        q.post(1, withK1(2.0));
        q.post(std::nullopt, withK1(3.0));
        const std::vector<WorkerCommand> got = q.take();
        QCOMPARE(got.size(), std::size_t(1));
        QCOMPARE(settingsOf(got[0]), (RunK1{{1, 2.0}, {std::nullopt, 3.0}}));
    }

    // One wake on its way at a time: the first command wakes the worker, the next ones
    // not until its tick has come, whatever was taken meanwhile (at a step boundary).
    void oneWakeAtATime() {
        WorkerCommands q;
        QVERIFY(q.push(command::Step{}));
        QVERIFY(!q.push(command::Step{}));
        QVERIFY(!q.post(1, withK1(1.0)).wake);
        QVERIFY(q.pending());
        q.take();
        QVERIFY(!q.pending());
        QVERIFY(!q.post(1, withK1(1.0)).wake);
        q.woken();
        QVERIFY(q.post(1, withK1(2.0)).wake);
        QVERIFY(!q.push(command::Reset{}));
    }

    // running(): the last Run or Pause asked, until the worker says it stopped by itself;
    // a Run asked after it stopped, not yet taken, stays the last word.
    void runningIsTheLastAsked() {
        WorkerCommands q;
        QVERIFY(!q.running());
        q.push(command::SetRunning{true});
        QVERIFY(q.running());
        q.stopped();  // the worker stopped before it took the Run
        QVERIFY(q.running());
        q.take();
        QVERIFY(q.running());
        q.stopped();
        QVERIFY(!q.running());
        q.push(command::SetRunning{true});
        q.push(command::SetRunning{false});
        QVERIFY(!q.running());
    }
};

QTEST_MAIN(TestWorkerCommands)
#include "test_worker_commands.moc"

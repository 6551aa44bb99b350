#include <QCoreApplication>
#include <cstdio>

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    std::printf("slidingarm %s\n", SLIDINGARM_VERSION);
    return 0;
}

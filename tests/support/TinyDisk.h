#pragma once
// A tiny tmpfs for the fault tests: a full disk and a read-only folder, for real.

#include <QByteArray>
#include <QFile>
#include <QString>
#include <QTemporaryDir>

#include <sys/mount.h>

namespace sa::test {

// A tmpfs of `kib` KiB mounted on a fresh directory for the test's lifetime.
// Needs CAP_SYS_ADMIN (root); otherwise valid() is false and the test skips.
class TinyDisk {
  public:
    explicit TinyDisk(int kib) {
        const QByteArray opts = "size=" + QByteArray::number(kib) + "k,mode=0777";
        mounted_ = dir_.isValid() && ::mount("tmpfs", QFile::encodeName(dir_.path()).constData(),
                                             "tmpfs", 0, opts.constData()) == 0;
    }
    ~TinyDisk() {
        if (mounted_) ::umount2(QFile::encodeName(dir_.path()).constData(), MNT_DETACH);
    }
    TinyDisk(const TinyDisk&) = delete;
    TinyDisk& operator=(const TinyDisk&) = delete;
    [[nodiscard]] bool valid() const { return mounted_; }
    [[nodiscard]] QString path() const { return dir_.path(); }
    bool makeReadOnly() {
        return ::mount("tmpfs", QFile::encodeName(dir_.path()).constData(), "tmpfs",
                       MS_REMOUNT | MS_RDONLY, nullptr) == 0;
    }

  private:
    QTemporaryDir dir_;
    bool mounted_ = false;
};

}  // namespace sa::test

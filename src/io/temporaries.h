// The temporary files noisegen has open, so that a signal can remove them:
// SIGINT, SIGTERM, SIGHUP and SIGPIPE during a render, bake or emit leave no
// ".NAME.tmp-*" behind and exit with the signal's conventional status
// (128 + its number). Only SIGKILL, which cannot be caught, leaves one.
#pragma once

namespace noisegen::io {

// Records a temporary; returns its slot, or -1 when every slot is taken (the
// file is then only removed by its owner).
int registerTemporary(const char* path);

// Forgets slot `slot` (the file was renamed into place or removed).
void releaseTemporary(int slot);

// Removes every registered temporary now, for a process about to end
// without running destructors (a hung device).
void removeTemporariesNow();

// Installs the handlers: each removes every registered temporary (unlink is
// async-signal-safe), restores the default action and raises the signal
// again. Call once, early in main().
void removeTemporariesOnSignals();

}  // namespace noisegen::io

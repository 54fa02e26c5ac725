// The files that belong to a recording and travel with it: its note, the
// mission report made of it, ... Each is named after the recording's whole
// file name with a kind after it, in the same folder:
//
//   2026-05-17_09-30-00.ronnyrec            the recording
//   2026-05-17_09-30-00.ronnyrec.note.txt   its note
//
// so copying a recording with the files that start with its name copies
// everything about it, a glob for recordings (*.ronnyrec) never lists a side
// file, and deleting, trashing or trimming a recording takes its side files
// with it.
#ifndef RONNY_RECORDING_SIDE_FILES_HPP
#define RONNY_RECORDING_SIDE_FILES_HPP

#include <string>
#include <vector>

namespace ronny::recording {

// The side file of `kind` ("note.txt", "report.png") of a recording.
std::string sideFilePath(const std::string &recordingPath, const std::string &kind);

// The side files of a recording that exist now, by name.
std::vector<std::string> sideFilesOf(const std::string &recordingPath);

} // namespace ronny::recording

#endif

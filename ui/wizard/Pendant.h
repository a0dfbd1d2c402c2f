#pragma once
// The operator's words at the pendant: what to select on a brand's teach pendant so that the position
// it shows is the TCP in the robot base frame (a pendant shows it in the active base / work object /
// user frame and tool, and the calibration needs the robot base), and why a typed or pasted TCP is
// refused (session::parseTcp), in the operator's language. Terms follow docs/glossary.md.

#include <QString>
#include <string>

#include "session/TcpText.h"

namespace wirecal::ui {

// One or two sentences in the pendant's own words, e.g. for "kuka": select BASE 0 ($NULLFRAME) and the
// wire adapter as TOOL. `brand` as stored in the session ("abb", "kuka", "fanuc", "ur", "staubli",
// "yaskawa", any case, see geometry::brandFromString); another or an empty brand gets the general hint.
// Plain text.
QString pendantFrameHint(const std::string& brand);

// Why a TCP text is not a position, naming the accepted formats: parseTcp's message, translated (in
// English exactly session::tcpTextErrorMessage). Empty for TcpTextError::None. Plain text.
QString tcpTextErrorText(session::TcpTextError error);

}  // namespace wirecal::ui

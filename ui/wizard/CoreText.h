#pragma once
// Texts that core produces in English, in the operator's language: sensor faults (by class, with
// core's technical detail kept for the tool tip) and the controller formats' descriptions.

#include <QString>

#include "exporters/Exporters.h"
#include "sensor/WireSensor.h"

namespace wirecal::ui {

// What went wrong and what to check, for the fault's class.
QString faultText(const sensor::Fault& fault);
// Core's own message, labelled as the technical detail.
QString faultDetail(const sensor::Fault& fault);
// "abb-rapid - ABB RAPID wobjdata (mm; quaternion q1 = w first, q1 >= 0)" in the operator's language.
QString formatLabel(exporters::Format format);

}  // namespace wirecal::ui

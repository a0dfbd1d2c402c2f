<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>SessionStatus</name>
    <message>
        <source>teaching</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>solved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exported</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>WireCal demo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The demo could not start: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>wirecal::ui::ExportPage</name>
    <message>
        <source>For &amp;robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;What</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Format</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export anyway, because:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>state the reason (it is written into the file&apos;s header)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Copy to clipboard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save to file...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>its base pose in the reference robot&apos;s frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the calibration tool frame G as its work object / user frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>robot %1&apos;s base as its user frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>clipboard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copied to the clipboard.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing to export: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The acceptance gate failed; exporting with the stated reason.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Blocked: the acceptance gate failed (validation samples do not agree with the result). Teach more or better poses, or state a reason to export anyway.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read back from the text within %1 mm and %2 deg.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>wirecal::ui::HistoryPage</name>
    <message>
        <source>not solved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 r95 %2 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>points only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h2&gt;Session history&lt;/h2&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search name, cell, robot, operator, id</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Operator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>From</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Date</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Result (r95 at tool)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Revises</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open read-only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Review the selected session as it was stored: nothing can be changed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re-&amp;solve with this version</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Solve the stored samples again with this version of WireCal and compare with the stored result.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Compare two</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select two solved sessions: the difference of every robot&apos;s pose at the tool and the bases.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Report (PDF)...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the calibration report of the selected session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;Solving the stored samples again...&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the calibration report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;Report written to &lt;b&gt;%1&lt;/b&gt;.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;The report could not be written:&lt;/b&gt; %1&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;The history needs the session database&lt;/b&gt;, which could not be opened: %1&lt;/p&gt;&lt;p&gt;Sessions are kept as files meanwhile; start WireCal with &lt;code&gt;--db FILE&lt;/code&gt; to use another database.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;No session matches the filter.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>&lt;p&gt;%n session(s). Select one to open, re-solve or report it; select two solved ones to compare them. The chart shows the drift of the selected session&apos;s cell.&lt;/p&gt;</source>
        <translation type="unfinished">
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Cannot open the session:&lt;/b&gt; %1&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;%1 &amp;rarr; %2&lt;/h3&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;i&gt;%1&lt;/i&gt;&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;table border=&apos;1&apos; cellpadding=&apos;4&apos;&gt;&lt;tr&gt;&lt;th&gt;Robot&lt;/th&gt;&lt;th&gt;at the tool (mm)&lt;/th&gt;&lt;th&gt;at the base (mm)&lt;/th&gt;&lt;th&gt;rotation (deg)&lt;/th&gt;&lt;th&gt;combined r95 at the tool (mm)&lt;/th&gt;&lt;th&gt;&lt;/th&gt;&lt;/tr&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;tr&gt;&lt;td&gt;%1&lt;/td&gt;&lt;td&gt;%2&lt;/td&gt;&lt;td&gt;%3&lt;/td&gt;&lt;td&gt;%4&lt;/td&gt;&lt;td&gt;%5&lt;/td&gt;&lt;td&gt;%6&lt;/td&gt;&lt;/tr&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;moved: more than the calibrations can explain&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>within the uncertainty</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;Re-solved: %1&lt;/h3&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Not re-solved:&lt;/b&gt; %1&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;Stored result by %1 on %2; solved again now by %3 from %4.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the same samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;samples that changed since&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;%1: differs by %2 mm at the tool, %3 mm at the base, %4 deg.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drift: select a session or a cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drift of %1 at the tool since its first calibration (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No solved calibration of %1 with a located robot yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 combined r95</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;Writing the report...&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>wirecal::ui::LiveReadout</name>
    <message>
        <source>--</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SENSOR OFF</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor is not connected: set it up and test the connection on the Setup page.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CONNECTING</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SENSOR FAULT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>STALE VALUE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>IMPLAUSIBLE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>STEADY: capture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>spread %1 mm over the last %2 readings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SETTLING: wait</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 readings since the robot moved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MOVING: wait</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>spread %1 mm: wait until the robot stands still</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>manual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MANUAL ENTRY</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type the wire length read from the sensor&apos;s display.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>wirecal::ui::ReviewPage</name>
    <message>
        <source>Point of use (reference frame, mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x, y, z, e.g. 1200, 0, 300</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Apply</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Report (PDF)...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The calibration report for the quality record: session, results, checks, the 3D view.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Position (mm, robot frame)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMS (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sd (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rejected samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the calibration report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report written to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The report could not be written: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;Solving ...&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;Nothing to review yet: every robot needs at least 4 samples at each of the three points.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;Teaching is not complete&lt;/h3&gt;&lt;p&gt;%1&lt;/p&gt;&lt;p&gt;The points fitted so far are listed below.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3 style=&apos;color:#b91c1c&apos;&gt;The calibration failed&lt;/h3&gt;&lt;p&gt;%1&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;Robot bases in the frame of %1&lt;/h3&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;%1&lt;/b&gt;: not located.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;%1&lt;/b&gt;: X %2, Y %3, Z %4 mm; A %5, B %6, C %7 deg (Rz Ry Rx)&lt;br&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1 sd: translation %1, %2, %3 mm; rotation %4, %5, %6 deg&lt;br&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Uncertainty: at the tool sd %1 mm (95 %: %2 mm); at the robot&apos;s base sd %3 mm (95 %: %4 mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; at the point of use sd %1 mm (95 %: %2 mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;Checks&lt;/h3&gt;&lt;ul&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;li&gt;Distance P%1-P%2: %3spread %4 mm&lt;/li&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;li&gt;Split-half repeatability %1 (%2): %3 mm, %4 deg&lt;/li&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;li&gt;Split-half %1: %2&lt;/li&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;li&gt;Acceptance gate: no validation samples (mark some captures as validation to check the result independently)&lt;/li&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;li&gt;Acceptance gate: %1 of %2 validation samples within their threshold: &lt;b&gt;%3&lt;/b&gt;&lt;/li&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>passed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FAILED</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;Warnings&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;%1&lt;/li&gt;&lt;/ul&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Residual per sample (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rejected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>residual (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sample</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>wirecal::ui::SessionController</name>
    <message>
        <source>The session database cannot be used: %1. Sessions are saved as files in %2 instead.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This session has no stored result to compare with.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not start a revision: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session %1 was exported: this change starts revision %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not save the session: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write the demo scene to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the demo is not running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot start the sensor simulator %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the sensor simulator did not start: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>robot %1 is not part of the demo cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This session is open read-only: start a new revision to add samples.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown robot %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter the TCP position (X, Y, Z in mm) from the pendant first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter the wire length in mm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor is not connected: go back to Setup and test the connection.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Captured sample %1 of point %2 for %3: %4 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not record the result: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Solve the calibration first (Review page).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not record the export: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>wirecal::ui::SetupPage</name>
    <message>
        <source>Session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session &amp;name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Operator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robots (two or more)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Brand (pendant convention, export format)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Add robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Remove robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference robot (results are in its base frame)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration tool: nominal cable exits in the tool frame G (optional, mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x, y, z in mm, e.g. %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Point %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wire sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Modbus TCP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Modbus RTU (serial)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Manual entry of wire lengths</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Demo simulator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Host</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Port</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Serial device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Baud</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop bits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>03 holding registers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>04 input registers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unit id</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Function</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>0-based address: Modicon 40001 is 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Register (0-based)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data type</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Word order differs between drivers of the same device: watch the live value while choosing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> mm/count</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Word order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Offset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Timeout</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Poll interval</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Test connection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A calibration needs at least two robots.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading %1 ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Demo: a simulated sensor serves the wire length of a simulated cell.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot %1 has no name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Two robots are named %1: give each a unique name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Point %1&apos;s nominal position is not x, y, z in mm: &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The demo simulator runs only in a demo session: start one from the Start page.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor settings: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>wirecal::ui::StartPage</name>
    <message>
        <source>&lt;h2&gt;Calibrate robots against each other&lt;/h2&gt;&lt;p&gt;Teach every robot&apos;s TCP to ten or more poses around each of the three cable-exit positions of the calibration tool while WireCal reads the wire length. WireCal then finds where every robot&apos;s base is.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Demo (no hardware)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Starts a simulated sensor and cell with two robots: click through the whole calibration.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session &amp;history</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Find, compare and re-solve earlier calibrations; see a cell&apos;s drift; write reports.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Earlier sessions&lt;/b&gt; (unfinished ones can be resumed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Operator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Resume / open selected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>As the system</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The language changes when WireCal is started next.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>WireCal demo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The demo could not start: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a session in the list first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This session was exported to the robots. Review it read-only, or start a revision: a new session with the same samples, linked to this one, that you can change.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Review read-only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start a &amp;revision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This session was exported: it is open read-only.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the session: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No earlier sessions yet.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>wirecal::ui::TeachPage</name>
    <message>
        <source>Point %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TCP position from the pendant (robot base frame)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>or paste: X 1295.78 Y -46.49 Z 1042.74</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accepts &apos;X 1295.78 Y -46.49 Z 1042.74&apos;, &apos;[1295.78, -46.49, 1042.74]&apos; and spreadsheet cells</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paste</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wire length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next &amp;demo pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The virtual pendant moves the simulated robot and fills in its TCP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Capture (Enter)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Validation sample (held out)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A validation sample is left out of the fit; the acceptance gate compares its wire length with the one the result predicts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wire (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>X (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Y (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Z (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Residual (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reject / restore</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>De&amp;lete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Undo delete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Guidance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>quality %p %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The demo robot moved: wait for STEADY, then capture.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rejected by the operator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sample %1 deleted. Undo brings it back.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; &amp;mdash; then teach %2 to ten or more poses 300-950 mm from the cable exit, spread in all directions, and capture each while the value is steady.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capture the median of the last readings (Enter)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capture is disabled while the sensor is not reading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capture is not possible now: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rejected: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>validation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 samples. At least 4 are needed for a first estimate, 10 or more for a good one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Point sd now %1 mm (target %2 mm).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About %1 more samples needed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target reached; teach %1 more to have ten.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target reached.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next pose: about X %1, Y %2, Z %3 mm (robot frame), direction from the exit (%4, %5, %6).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The teach points lie close to one plane: vary the height.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>wirecal::ui::WizardWindow</name>
    <message>
        <source>1  Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>2  Setup</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3  Teach</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>4  Review</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>5  Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>History</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt; &amp;Back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Next &gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ready</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Setup</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>WireCal - %1%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (read-only)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>

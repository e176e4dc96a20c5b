<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="en_US">
<context>
    <name>QObject</name>
    <message>
        <source>%1: cannot write (%2)</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>joint initials</name>
    <message>
        <source>H</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>N</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RS</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RE</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RW</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>LS</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>LE</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>LW</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RH</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RK</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>RA</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>LH</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>LK</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>LA</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>joints</name>
    <message>
        <source>Head</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Neck</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Right shoulder</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Right elbow</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Right wrist</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Left shoulder</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Left elbow</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Left wrist</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Right hip</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Right knee</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Right ankle</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Left hip</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Left knee</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Left ankle</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>mvreid studio: multi-view people re-identification</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Show the cameras of a calibration file.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Only these camera ids (comma separated).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Open a dataset folder.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Show this frame-set index.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Open the built-in demo folder.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Render into a PNG file and exit.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>With --screenshot: only this panel (%1).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>User interface language (en, it); default: the system's.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Window size for --screenshot, WxH.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Before --screenshot: run fusion and/or matching (comma separated) on all frame-sets.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>With --dataset: open these fusion results files (mvreid fuse --output); more may follow as arguments.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>More results files for --results.</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>mvreid::AnnotationController</name>
    <message>
        <source>&amp;Undo</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Undo the last edit and go to where it was made</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Undone: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Redone: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Delete joint</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Toggle &amp;visible/occluded</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Swap &amp;left and right</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Accept proposed joint</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Accept proposals in this &amp;view</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Accept proposals in &amp;every view</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>Accepted %n proposed joint(s) in every view</source>
        <translation><numerusform>Accepted %n proposed joint in every view</numerusform><numerusform>Accepted %n proposed joints in every view</numerusform></translation>
    </message>
    <message>
        <source>Add &amp;person</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Assign &amp;identity</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Copy from previous frame-set</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>Copied %n joint(s) from the previous frame-set</source>
        <translation><numerusform>Copied %n joint from the previous frame-set</numerusform><numerusform>Copied %n joints from the previous frame-set</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>%1; %n left out for their warning</source>
        <translation><numerusform>%1; %n left out for its warning</numerusform><numerusform>%1; %n left out for their warning</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>Assigned identity %1 in %n view(s)</source>
        <translation><numerusform>Assigned identity %1 in %n view</numerusform><numerusform>Assigned identity %1 in %n views</numerusform></translation>
    </message>
    <message>
        <source>Detection picked: choose its identity and press I, or add a person from it (P)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Accepted the proposal</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>Accepted %n proposed joint(s)</source>
        <translation><numerusform>Accepted %n proposed joint</numerusform><numerusform>Accepted %n proposed joints</numerusform></translation>
    </message>
</context>
<context>
    <name>mvreid::AnnotationHistoryView</name>
    <message>
        <source>Select an entry to undo or redo up to it</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&lt;opened&gt;</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>mvreid::AnnotationPanel</name>
    <message>
        <source>People: the person being annotated; the colour is theirs in every view</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Add</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Add a person and annotate them (P)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>From detection</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>A new person whose annotation is the detection picked with Shift+click</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Merge...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Make every annotation of this person another person's</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Remove</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Remove this person and their annotations</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>shown instead of the id</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>clothing, role: what tells them apart</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Name</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Description</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Identity</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Identity to give the current person's annotation</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Assign identity</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Give the current annotation the chosen identity (I)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>in every view</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Assign in every view of the frame-set, not only the current one</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Sequence mode</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>After each click, arm the next joint still missing in that view</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Carry forward</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Propose the previous frame-set's skeleton for the joints this one cannot triangulate yet</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source> px</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Proposals whose marks disagree by more than this are drawn as warnings and left out of Accept all</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Warn above</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>● placed, ◐ occluded, ○ proposed, ! proposed with a warning, · missing, ✕ no image; click a cell to arm the joint in that view</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Accept (A)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>This view</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Accept every proposal of this person in the current view (Ctrl+A)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Every view</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Accept every proposal of this person in every view (Shift+A)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Added a person from the detection</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Accepted the proposal</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>Accepted %n proposed joint(s)</source>
        <translation><numerusform>Accepted %n proposed joint</numerusform><numerusform>Accepted %n proposed joints</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>Accepted %n proposed joint(s) in every view</source>
        <translation><numerusform>Accepted %n proposed joint in every view</numerusform><numerusform>Accepted %n proposed joints in every view</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>Assigned identity %1 in %n view(s)</source>
        <translation><numerusform>Assigned identity %1 in %n view</numerusform><numerusform>Assigned identity %1 in %n views</numerusform></translation>
    </message>
    <message>
        <source>Added person %1 from the detection</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Added person %1: mark their joints</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>%1; %n left out for their warning</source>
        <translation><numerusform>%1; %n left out for its warning</numerusform><numerusform>%1; %n left out for their warning</numerusform></translation>
    </message>
    <message>
        <source>Merging needs two people</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Merge person</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Merge %1 into:</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>Merged %1 into %2 (%n view(s))</source>
        <translation><numerusform>Merged %1 into %2 (%n view)</numerusform><numerusform>Merged %1 into %2 (%n views)</numerusform></translation>
    </message>
    <message>
        <source>Remove person</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>Remove %1 and their %n annotated view(s)? (Undo brings them back.)</source>
        <translation><numerusform>Remove %1 and their %n annotated view? (Undo brings it back.)</numerusform><numerusform>Remove %1 and their %n annotated views? (Undo brings them back.)</numerusform></translation>
    </message>
    <message>
        <source>Removed %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Joint</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>Frame-set %1: %2/%3 views, %n person(s), %4/%5 joints</source>
        <translation><numerusform>Frame-set %1: %2/%3 views, %n person, %4/%5 joints</numerusform><numerusform>Frame-set %1: %2/%3 views, %n persons, %4/%5 joints</numerusform></translation>
    </message>
    <message>
        <source> — complete</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Nobody is listed yet: Add a person (P) to start</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>mvreid::AnnotationSession</name>
    <message>
        <source>frame-set %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>person %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>place %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>move %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>clear %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>mark %1 occluded</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>mark %1 visible</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>swap left and right</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>accept proposed %1</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>accept %n proposed joint(s)</source>
        <translation><numerusform>accept %n proposed joint</numerusform><numerusform>accept %n proposed joints</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>accept %n proposed joint(s) in every view</source>
        <translation><numerusform>accept %n proposed joint in every view</numerusform><numerusform>accept %n proposed joints in every view</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>copy %n joint(s) from frame-set %1</source>
        <translation><numerusform>copy %n joint from frame-set %1</numerusform><numerusform>copy %n joints from frame-set %1</numerusform></translation>
    </message>
    <message>
        <source>give identity %1</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>annotate %n joint(s) from a detection</source>
        <translation><numerusform>annotate %n joint from a detection</numerusform><numerusform>annotate %n joints from a detection</numerusform></translation>
    </message>
    <message>
        <source>add person</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>clear the name</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>name "%1"</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>describe as "%1"</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>new id %1</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>merge into %1 (%n view(s))</source>
        <translation><numerusform>merge into %1 (%n view)</numerusform><numerusform>merge into %1 (%n views)</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>remove with %n annotated view(s)</source>
        <translation><numerusform>remove with %n annotated view</numerusform><numerusform>remove with %n annotated views</numerusform></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Open a dataset first</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Add a person first (People: Add, or P)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>No such view</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>The image of %1 cannot be shown: nothing is placed there</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Click outside the image of %1: nothing placed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Not marked in this view</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>%n proposal(s) left out: their error is above the warning threshold (A accepts one)</source>
        <translation><numerusform>%n proposal left out: its error is above the warning threshold (A accepts it)</numerusform><numerusform>%n proposals left out: their error is above the warning threshold (A accepts one)</numerusform></translation>
    </message>
    <message>
        <source>No proposal here</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Nothing to copy from the previous frame-set</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Pick a detection first (Shift+click)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 is already annotated in camera %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Nothing changed</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>mvreid::CameraView</name>
    <message>
        <source>loading...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 (%2 px)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 (%2 px)!</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>⚠ %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 (no image)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>T%1 (filled)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>T%1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>fused joint: ● within %1 px of the annotation, ✕ beyond</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>mvreid::ChartView</name>
    <message>
        <source>Right click: enlarge, export PNG or SVG, export the data as CSV</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Enlarge in its own window</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Export failed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Export PNG...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Export chart as PNG</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Export SVG...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Export chart as SVG</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>SVG drawings (*.svg)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Export data (CSV)...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Export chart data as CSV</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Chart</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1: cannot encode the PNG</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>mvreid::FrameSetBrowser</name>
    <message>
        <source>Frame-set</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Time (s)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>State</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>fused</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>matched</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Play</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Play / pause through the frame-sets (Space)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source> /s</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Frame-sets per second while playing</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Pause</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Filter (index, state: annotated, partly annotated, fused, matched)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Incomplete only</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Only the frame-sets where someone is not annotated in every view yet (N goes to the next one)</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>%1/%2 views, %n person(s), %3/%4 joints</source>
        <translation><numerusform>%1/%2 views, %n person, %3/%4 joints</numerusform><numerusform>%1/%2 views, %n persons, %3/%4 joints</numerusform></translation>
    </message>
    <message>
        <source>annotated</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>partly annotated</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>mvreid::FrameSetImages</name>
    <message>
        <source>image missing: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>cannot read %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cannot show an image: %1</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>mvreid::FusionPanel</name>
    <message>
        <source>Run on selected frame-sets</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Frame-set</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>Running on %n frame-set(s)...</source>
        <translation><numerusform>Running on %n frame-set...</numerusform><numerusform>Running on %n frame-sets...</numerusform></translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Error (px)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>simulated</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>PBD</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Best detection, %1 (px)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Fuse the frame-sets selected in the Frame-sets list (Ctrl+R)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Settings</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Show or hide the method and detector settings</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>the dataset's runs/ folder</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Every run is saved here as it goes (a results file per run)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Choose...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Save runs in</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cannot save runs in %1: %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>no run</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cancelled before the first frame-set; still showing %1.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cancelled after %1 of %2 frame-sets: kept as an incomplete run in the Runs list; still showing %3.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>No fusion run yet: choose the method and the detector, select frame-sets and run (or File &gt; Open results).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;%2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source> (incomplete: stopped before the end)</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>%n frame-set(s)</source>
        <translation><numerusform>%n frame-set</numerusform><numerusform>%n frame-sets</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>%n people</source>
        <translation><numerusform>%n person</numerusform><numerusform>%n people</numerusform></translation>
    </message>
    <message>
        <source>; mean reprojection error %1 px</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>Floor under %n ankle(s); statures %1 / %2 / %3 m (min / median / max)</source>
        <translation><numerusform>Floor under %n ankle; statures %1 / %2 / %3 m (min / median / max)</numerusform><numerusform>Floor under %n ankles; statures %1 / %2 / %3 m (min / median / max)</numerusform></translation>
    </message>
    <message>
        <source>; everybody stands on it</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>frame-set %1 person %2</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>; %n implausible (not standing on it): %1</source>
        <translation><numerusform>; %n implausible (not standing on it): %1</numerusform><numerusform>; %n implausible (not standing on it): %1</numerusform></translation>
    </message>
    <message>
        <source>No floor found under the people (too few ankles)</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>Against the annotations (%n picture(s)): mean pose error single camera %1 px, fused %2 px</source>
        <translation><numerusform>Against the annotations (%n picture): mean pose error single camera %1 px, fused %2 px</numerusform><numerusform>Against the annotations (%n pictures): mean pose error single camera %1 px, fused %2 px</numerusform></translation>
    </message>
    <message>
        <source>No annotated person matches a fused one: no pose error to show.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>People</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Reprojection (px)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Implausible</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Fused, %1 (px)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source> (pictures)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Pose error per picture (eq. 4.1), %1 detector</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>single camera</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>reprojection</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Reprojection error per person</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Mean error (px)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>person %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cannot run: %1</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>mvreid::FusionRuns</name>
    <message>
        <source>Open a dataset before its results</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>No run to save</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>mvreid::HelpMenu</name>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;About mvreid studio</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>About mvreid studio</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&lt;b&gt;mvreid studio %1&lt;/b&gt;&lt;br&gt;People re-identification in calibrated multi-camera networks.&lt;br&gt;&lt;br&gt;Qt %2&lt;br&gt;VTK %3&lt;br&gt;PCL %4&lt;br&gt;OpenCV %5</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&lt;table&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Page Down, Right&lt;/b&gt;&lt;/td&gt;&lt;td&gt;next frame-set&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Page Up, Left&lt;/b&gt;&lt;/td&gt;&lt;td&gt;previous frame-set&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;N&lt;/b&gt;&lt;/td&gt;&lt;td&gt;next incomplete frame-set&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;P&lt;/b&gt;&lt;/td&gt;&lt;td&gt;add a person (from the picked detection, if any)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Click&lt;/b&gt;&lt;/td&gt;&lt;td&gt;place the armed joint (on the image only)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Drag&lt;/b&gt;&lt;/td&gt;&lt;td&gt;move a joint (kept on the image)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td colspan=2&gt;Keys act on the view under the mouse and on the joint under it, else the armed one:&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Delete&lt;/b&gt;&lt;/td&gt;&lt;td&gt;clear the joint&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;V&lt;/b&gt;&lt;/td&gt;&lt;td&gt;toggle visible/occluded&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;M&lt;/b&gt;&lt;/td&gt;&lt;td&gt;swap left and right&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;A&lt;/b&gt;&lt;/td&gt;&lt;td&gt;accept the proposal (under the mouse, else the armed joint's)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+A&lt;/b&gt;&lt;/td&gt;&lt;td&gt;accept the person's proposals in this view&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Shift+A&lt;/b&gt;&lt;/td&gt;&lt;td&gt;accept the person's proposals in every view&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+Shift+C&lt;/b&gt;&lt;/td&gt;&lt;td&gt;copy the previous frame-set's joints where they are missing&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;I&lt;/b&gt;&lt;/td&gt;&lt;td&gt;assign the chosen identity to the current annotation&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Shift+click&lt;/b&gt;&lt;/td&gt;&lt;td&gt;pick a detection (then I makes it an annotation)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+Z; Ctrl+Y, Ctrl+Shift+Z&lt;/b&gt;&lt;/td&gt;&lt;td&gt;undo; redo (both go to where the edit was made)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;J&lt;/b&gt;&lt;/td&gt;&lt;td&gt;joint initials always shown&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Wheel, right drag&lt;/b&gt;&lt;/td&gt;&lt;td&gt;zoom, pan a view&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;F&lt;/b&gt;&lt;/td&gt;&lt;td&gt;fit the views&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Double click&lt;/b&gt;&lt;/td&gt;&lt;td&gt;enlarge a view / back to the grid (places nothing)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Home&lt;/b&gt;&lt;/td&gt;&lt;td&gt;reset the 3D view&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&lt;tr&gt;&lt;td&gt;&lt;b&gt;Z&lt;/b&gt;&lt;/td&gt;&lt;td&gt;maximise the current view / back to the grid&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;F11&lt;/b&gt;&lt;/td&gt;&lt;td&gt;the views only / back to the panels&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Space&lt;/b&gt;&lt;/td&gt;&lt;td&gt;play / pause the frame-sets&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+Shift+O&lt;/b&gt;&lt;/td&gt;&lt;td&gt;open fusion results&lt;/td&gt;&lt;/tr&gt;</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>mvreid::MainWindow</name>
    <message>
        <source>mvreid studio</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Saved %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Frame-sets</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>3D scene</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Annotation</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>History</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Open dataset...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Open dataset folder</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cannot open dataset</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Open &amp;calibration...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Open calibration</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Calibrations (*.json *.yaml *.yml *.txt);;All files (*)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cannot open calibration</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Recent datasets</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Save annotations</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Best detection (PBD)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Fused skeleton</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>All candidates</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Ground truth</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Fit views</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Reset 3D view</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Next frame-set</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Previous frame-set</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Run</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 - mvreid studio</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Opened calibration %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Opened dataset %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>No demo dataset in %1 and no Panoptic demo calibration at %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Frame-set %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>No frame-set</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Camera %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Mark %1 of %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>View</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Fusion</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Fusion on selected frame-sets</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Matching</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Matching</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Saved the run in %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Runs</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Compare runs</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Opened results %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Open &amp;results...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Open results</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Open the dataset the results belong to first.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Open fusion results</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Fusion results (*.json);;All files (*)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cannot open results</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Save results &amp;as...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>No fusion run to save</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Save fusion results</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Fusion results (*.json)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cannot save results</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Play / pause</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Ma&amp;ximise the current view</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Views only</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Reset &amp;layout</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Next &amp;incomplete frame-set</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Every other frame-set is complete</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Joint &amp;initials</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Write each annotated joint's initials beside it (always shown under the mouse)</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>%n image(s) missing, first: %1</source>
        <translation><numerusform>%n image missing: %1</numerusform><numerusform>%n images missing, first: %1</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>skipped %n run file(s): %1</source>
        <translation><numerusform>skipped %n run file: %1</numerusform><numerusform>skipped %n run files: %1</numerusform></translation>
    </message>
    <message>
        <source>Opened dataset %1; %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Add a person to annotate (P)</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>mvreid::MatchingPanel</name>
    <message>
        <source>Descriptor default</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Skeleton parts matching (SPM)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Full skeleton matching (FSM)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>FSM, same camera</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Annotated skeletons</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Descriptors</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Distance</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Strategy</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Skeletons</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Gallery</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Theta</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Head</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Upper torso</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Arms</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Hands</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Lower torso</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Legs</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Feet</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>From detection rates</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Run matching</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Method</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Rank-1 (%)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>nAUC (%)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>mAP (%)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Queries</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Choose at least one descriptor.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Matching...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Failed: %1</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>%n method(s) evaluated</source>
        <translation><numerusform>%n method evaluated</numerusform><numerusform>%n methods evaluated</numerusform></translation>
    </message>
    <message>
        <source>Cumulative matching characteristic</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Rank</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Recognition rate (%)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Frame-set</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Person</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>#%1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>absent</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Per person...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Pick the model frame-sets of each person</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Checked: that frame-set supplies the person's gallery model</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Query %1 in frame-set %2: rank %3</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Query %1 in frame-set %2: not in the gallery</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>The skeletons whose joints the descriptors are taken at: the annotated ones or a fusion run's</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Theta = the chosen run's detection rate per joint group against the annotations (Table 4.1)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>No annotated person matches that run's people: no detection rates.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Fused: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Gallery frame-sets, e.g. 0 or 0-2,5, per person p1=0;p2=3, or leave-one-out</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Leave one out</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Each frame-set in turn gives the queries, all the others the gallery</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Patches from the person</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Each joint's part of the 3D body, on the foreground against the median background; joints hidden by others left out</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Matching: %1 (%2/%3)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Sampling options</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>mvreid::OptionForm</name>
    <message>
        <source>Browse...</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>mvreid::RankingBrowser</name>
    <message>
        <source>Select a query to see its ranking.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&lt;tr&gt;&lt;th&gt;Joint&lt;/th&gt;&lt;th&gt;distance&lt;/th&gt;&lt;th&gt;share&lt;/th&gt;&lt;/tr&gt;</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>mvreid::RunComparisonPanel</name>
    <message>
        <source>Swap A and B</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>CSV...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Export the table as CSV</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>A</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>B</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Per frame-set</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Per picture (Figs. 4.3/4.4)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Export the comparison as CSV</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Export failed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Two runs are needed: run fusion twice (e.g. best detections and MRE) or open results files, then choose A and B.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Choose the runs A and B.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>A: %1&lt;br&gt;B: %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Mean reprojection error A %1 px, B %2 px; %3 of A's %4 people found by B too, %5 m apart on average</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Mean pose error against the annotations: A %1 px, B %2 px (B - A %3 px)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>No annotations match these people: pose errors need ground truth.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Frame-set</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>People A</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>People B</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Both</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Apart (m)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Reproj. A (px)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Reproj. B (px)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Single camera (px)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Pose A (px)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Pose B (px)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>B - A (px)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Mean pose error per frame-set (eq. 4.1)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Error (px)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Single camera</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>A: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>B: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Mean reprojection error per frame-set</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Pose error per picture (Figs. 4.3/4.4)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Picture</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>MRE reprojection error</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Nothing to export: choose two runs</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1: cannot write (%2)</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>mvreid::RunsPanel</name>
    <message>
        <source>Open...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Open a results file of mvreid fuse or of an earlier session (Ctrl+Shift+O)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Save as...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Save the current run to another file</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Compare</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Compare the two selected runs (or the current one with the one before) frame-set by frame-set</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Forget</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Remove the selected run from the list (its file stays)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Run</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Frame-sets</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>People</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>State</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>File</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>cancelled</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>complete</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>incomplete</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>options</name>
    <message>
        <source>Detector</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Noise</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Pixel noise (standard deviation)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Left/right swaps</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Left/right swap probability</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Outliers</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Outlier probability per joint</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Seed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Random seed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Fusion</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Method</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>How each person's views are fused (§2.3)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Best detections</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Parts-cluster centroids</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Minimum reprojection error (MRE)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Flip-aware</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Also try every candidate with left and right exchanged</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Robust views</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Drop a view whose error dominates (3 or more views)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Fuse on the floor</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Fuse twice: find the floor under the people of the first fusion, then fuse every frame-set again on it (legs that do not reach it left out, people who do not stand on it refused)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Robust joints</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Per joint seen in 3 or more views, leave out the view that dominates its error (e.g. an ankle put on the knee of a person whose legs leave the image)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Candidates per view (k)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Candidates per person and view</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>World up</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>The calibration world's up axis (e.g. -y for CMU Panoptic, z for Pose2Sim): the floor is levelled along it</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>from the people</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Minimum views</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Views a person must be seen in (0: 3 on rigs of 4 or more cameras, else 2)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>automatic</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Two-view people behind others</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>With a floor and 3 or more views asked for: also people seen in 2 views whom every other view that could see them explains (a free candidate on them, or a nearer person over them)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>MRE search</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>exact: branch and bound, proven minimal; fast: polynomial in views and candidates, proven minimal when a short exact check closes the gap; auto: exact on small search spaces, fast beyond</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Auto (exact on small spaces)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Exact</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Fast (large rigs)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Where each view's 2D candidates come from: the parts-based detector, a simulation from the annotations, or detections of other tools (see `mvreid import detections`)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Simulated (from the annotations)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Parts-based detector (PBD)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Imported detections</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Detections</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>The dataset's source of imported detections (default: the only one)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>the only one</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Minimum confidence</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Imported joints below this confidence are left out</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Model</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Parts model (.mat) of the original release, e.g. PARSE_model.mat</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>MATLAB models (*.mat)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Detection width</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Images are downscaled to fit this size before detection</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Detection height</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Detection scales</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Detection sizes relative to the target, separated by commas (e.g. 1,1.5,2): people too small for the model at the target size are found at a larger one</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>NMS overlap</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Non-maximum suppression with this overlap (the original uses 0.1); off keeps the candidates around each person for grouping</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>off</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Detector candidates per view</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Candidates the detector keeps per view before grouping</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Root threshold</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Root score threshold of the detector</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Detection threads</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Threads of the detector</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Tracking</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Follow people over frame-sets</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Follow people over the frame-sets: a track id per person, gaps filled, filters and priors per track</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Gate</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Metres a person may be from where the track is expected (plus the fastest motion per second unseen)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Fastest motion</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Fastest motion of a person</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Longest gap</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Frame-sets a track may miss; joints and people missing this long are filled in</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Smoothing</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>butterworth: zero-lag, forward-backward; one-euro: causal, for live use; none</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>None</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Butterworth (zero lag)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>One-euro (causal)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Cut-off</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Butterworth cut-off, below half the frame-set rate</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Order</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Butterworth order of each pass</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Still cut-off</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>One-euro cut-off of a still joint</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Speed coefficient</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>One-euro cut-off added per m/s of speed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Speed cut-off</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>One-euro cut-off of its speed estimate</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Bone-length prior</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Fuse each frame-set again with the track's median bone lengths as a soft prior</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Bone tolerance</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Metres off its length at which a bone costs as much as a typical observation's error</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Consistent facing</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Exchange left and right where that keeps the person facing the way they face in the frame-sets around (flip-aware fusion cannot tell; wrong for people who turn quickly)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Facing window</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Seconds around a frame-set whose facings it must agree with</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Matching</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Gallery</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Gallery models: frame-sets for everybody (0-2,7), per person (p1=0,4;p2=3), or leave-one-out (each frame-set in turn the queries, the others the gallery)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Descriptor</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>The descriptor taken at each joint</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Distance</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Between two descriptors: correlation, chi-square, intersection or bhattacharyya for histograms, euclidean for SIFT and SURF</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>each descriptor's default (correlation, euclidean)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Strategy</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Skeleton parts matching (spm), full skeleton matching (fsm), or fsm between views of the same camera (§3.3)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Skeleton parts matching (SPM)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Full skeleton matching (FSM)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>FSM, same camera</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Every method</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Evaluate every descriptor, distance and strategy (Table 4.2)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Joint weights</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Joint weights: 14 values, 7 per joint group, or default (Table 4.1)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Threads</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Matching threads</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Sampling</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Histogram bins</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Histogram bins per dimension (8 for RGB and HSV, 16 for rg by default)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>the descriptor's default</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Square side</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Square patches: side as a fraction of the skeleton height</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Patches</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>With fused results: body (each joint's part of the projected 3D body, on the person's pixels) or squares (a square at each reprojected joint, the method's §3.1)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Parts of the body</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Squares at the joints</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Mask the squares</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>With square patches: keep only the person's pixels of each square</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Background</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Empty scene per camera for the person masks: median (of the recording's frame-sets), none, or a folder of &lt;camera&gt;.png|jpg</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Background frame-sets</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Frame-sets the median background uses at most</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Foreground threshold</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Summed BGR difference from the background above which a pixel is a person's</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Body scale</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Scale of the body shape around the 3D skeleton</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Minimum joint pixels</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>A joint with fewer visible pixels of its part of the body is not described</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Keep occluded joints</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Describe joints hidden by another person too</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Facing</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Which evidence decides the way each person faces (faces in the head region, face keypoints of imported detections, the direction of travel of a track): a person it says is mirrored has left and right exchanged as a whole</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>All that apply</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>None (as fused)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Faces</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Face keypoints</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Direction of travel</source>
        <translation type="unfinished" />
    </message>
</context>
</TS>
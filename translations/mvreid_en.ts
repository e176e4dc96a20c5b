<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="en_US">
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
</context>
<context>
    <name>mvreid::AnnotationSession</name>
    <message>
        <source>Place %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Clear %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Toggle visibility of %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Swap left and right</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>Copy %n annotation(s) from the previous frame-set</source>
        <translation><numerusform>Copy %n annotation from the previous frame-set</numerusform><numerusform>Copy %n annotations from the previous frame-set</numerusform></translation>
    </message>
    <message>
        <source>Assign identity %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Accept proposed %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Annotate %1 from a detection</source>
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
</context>
<context>
    <name>mvreid::FrameSetBrowser</name>
    <message>
        <source>Filter (index, state: annotated, fused, matched)</source>
        <translation type="unfinished" />
    </message>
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
    <message numerus="yes">
        <source>annotated (%n view(s))</source>
        <translation><numerusform>annotated (%n view)</numerusform><numerusform>annotated (%n views)</numerusform></translation>
    </message>
    <message>
        <source>fused</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>matched</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>mvreid::FusionPanel</name>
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
        <source>Flip-aware (also try left/right exchanged)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Robust (drop a dominating view)</source>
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
        <source>PARSE_model.mat</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Browse...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Parts model</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>MATLAB models (*.mat)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Method</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Candidates per view (k)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Detector</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Model</source>
        <translation type="unfinished" />
    </message>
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
    <message>
        <source>Fused error (px)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>MRE reprojection (px)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>The parts-based detector needs a model file.</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>Running on %n frame-set(s)...</source>
        <translation><numerusform>Running on %n frame-set...</numerusform><numerusform>Running on %n frame-sets...</numerusform></translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Failed: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Pose error per picture (eq. 4.1)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Fused (%1)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>MRE reprojection error</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Picture</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Error (px)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 pictures in %2 frame-set(s); mean pose error: single camera %3 px, fused %4 px</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source> px</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Images are downscaled to fit this size before detection</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>off</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Non-maximum suppression overlap (the original uses 0.1); off keeps the candidates around each person for grouping</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Detection size</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>NMS overlap</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Detector candidates per view</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Robust joints (per joint, drop a dominating view)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Best detection (px)</source>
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
        <source>Single-camera best detection (%1)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Imported: %1</source>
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
        <source>Person identity being annotated</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Sequence mode (arm the next joint after placing)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Person</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Joint</source>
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
        <source>&amp;Undo</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>&amp;Redo</source>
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
        <source>&amp;Copy from previous frame-set</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>Copied %n annotation(s)</source>
        <translation><numerusform>Copied %n annotation</numerusform><numerusform>Copied %n annotations</numerusform></translation>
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
        <source>Keyboard shortcuts</source>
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
        <source>Cannot read image %1</source>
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
    <message numerus="yes">
        <source>Accepted %n proposal(s)</source>
        <translation><numerusform>Accepted %n proposal</numerusform><numerusform>Accepted %n proposals</numerusform></translation>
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
        <source>Identity</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Assign &amp;identity</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>No dataset open</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Choose an identity to assign</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>The annotation already has identity %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>No annotation of %1 to assign</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>%1 is already annotated in camera %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Assign identity %1</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <source>Assigned identity %1 in %n view(s)</source>
        <translation><numerusform>Assigned identity %1 in %n view</numerusform><numerusform>Assigned identity %1 in %n views</numerusform></translation>
    </message>
    <message>
        <source>&lt;table&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Page Down, Right&lt;/b&gt;&lt;/td&gt;&lt;td&gt;next frame-set&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Page Up, Left&lt;/b&gt;&lt;/td&gt;&lt;td&gt;previous frame-set&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Click&lt;/b&gt;&lt;/td&gt;&lt;td&gt;place the armed joint&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Drag&lt;/b&gt;&lt;/td&gt;&lt;td&gt;move a joint&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Delete&lt;/b&gt;&lt;/td&gt;&lt;td&gt;clear the armed joint in the current view&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;V&lt;/b&gt;&lt;/td&gt;&lt;td&gt;toggle visible/occluded&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;M&lt;/b&gt;&lt;/td&gt;&lt;td&gt;swap left and right&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;A&lt;/b&gt;&lt;/td&gt;&lt;td&gt;accept the proposed joint in the other views&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;I&lt;/b&gt;&lt;/td&gt;&lt;td&gt;assign the chosen identity to the current annotation&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Shift+click&lt;/b&gt;&lt;/td&gt;&lt;td&gt;pick a detection (then I makes it an annotation)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+Z, Ctrl+Shift+Z&lt;/b&gt;&lt;/td&gt;&lt;td&gt;undo, redo&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Wheel, right drag&lt;/b&gt;&lt;/td&gt;&lt;td&gt;zoom, pan a view&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;F&lt;/b&gt;&lt;/td&gt;&lt;td&gt;fit the views&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Double click&lt;/b&gt;&lt;/td&gt;&lt;td&gt;enlarge a view / back to the grid&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Home&lt;/b&gt;&lt;/td&gt;&lt;td&gt;reset the 3D view&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
        <translation type="unfinished" />
    </message>
    <message>
        <source>Detection picked: choose its identity and press I</source>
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
        <source>Fused skeletons (last fusion run)</source>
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
        <source>Gallery frame-sets, e.g. 0 or 0-2,5, or per person p1=0;p2=3</source>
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
</TS>
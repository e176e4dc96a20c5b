<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.mvreid.studio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>BSD-3-Clause</project_license>
  <name>mvreid studio</name>
  <summary>Re-identify people across calibrated camera networks</summary>
  <summary xml:lang="it">Re-identifica persone in reti di telecamere calibrate</summary>
  <description>
    <p>
      The studio estimates each person's 2D pose in every view of a calibrated multi-camera
      network, fuses the views into one 3D skeleton, describes the person at the reprojected
      joints and matches that signature against a gallery.
    </p>
    <p>Researchers use it to:</p>
    <ul>
      <li>annotate ground-truth joints with triangulated proposals in the other views</li>
      <li>compare fusion methods frame by frame against the ground truth</li>
      <li>browse re-identification rankings and their CMC curves</li>
    </ul>
  </description>
  <launchable type="desktop-id">mvreid-studio.desktop</launchable>
  <provides>
    <binary>mvreid-studio</binary>
    <binary>mvreid</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>ImageProcessing</category>
  </categories>
  <url type="homepage">https://github.com/mvreid/mvreid</url>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-12">
      <description>
        <p>First release: calibration import, annotation, fusion and matching.</p>
      </description>
    </release>
  </releases>
</component>

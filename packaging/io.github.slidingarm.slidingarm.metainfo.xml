<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata: what software centres show. The newest <release>
     must carry the CMake project version (checked by packaging_metainfo_version). -->
<component type="desktop-application">
  <id>io.github.slidingarm.slidingarm</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>slidingarm</name>
  <summary>Simulate fuzzy sliding mode control of a two-link robot arm</summary>
  <developer_name>The slidingarm authors</developer_name>
  <description>
    <p>
      slidingarm is a desktop simulator of robust control for a two-link robot arm,
      built around the Type-2 fuzzy nonsingular fast terminal sliding mode controller
      (NFTSMC) of “Nonsingular Fast Terminal Sliding Mode Controller for a Robotic
      System: A Fuzzy Approach” (L. Alnufaie, IEEE Access 11, 2023), together with
      the controllers it is compared against.
    </p>
    <ul>
      <li>Tweak controller gains on a running arm and watch the tracking error, torques and sliding variables</li>
      <li>Compare the fuzzy NFTSMC with fuzzy and terminal sliding mode controllers by RMS tracking error</li>
      <li>Run scenarios headless from the command line and write trajectories and metrics to files</li>
    </ul>
    <p>
      It is meant for lecturers who show why a sliding surface works, students who
      experiment with gains, and researchers who reproduce the paper’s results.
    </p>
  </description>
  <launchable type="desktop-id">io.github.slidingarm.slidingarm.desktop</launchable>
  <provides>
    <binary>slidingarm</binary>
  </provides>
  <url type="homepage">https://github.com/slidingarm/slidingarm</url>
  <url type="bugtracker">https://github.com/slidingarm/slidingarm/issues</url>
  <categories>
    <category>Education</category>
    <category>Science</category>
  </categories>
  <keywords>
    <keyword>robot</keyword>
    <keyword>control</keyword>
    <keyword>sliding mode</keyword>
    <keyword>fuzzy</keyword>
    <keyword>simulation</keyword>
  </keywords>
  <screenshots>
    <screenshot type="default">
      <caption>The arm tracking a sine reference with live plots of error and torque</caption>
      <image type="source">https://raw.githubusercontent.com/slidingarm/slidingarm/main/docs/screenshot.png</image>
    </screenshot>
  </screenshots>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13">
      <description>
        <p>First release.</p>
        <ul>
          <li>The two-link arm of the paper, simulated with Bullet or analytically</li>
          <li>Type-2 fuzzy NFTSMC, FSMC and TSMC controllers</li>
          <li>An interactive window with live gain tweaking and plots</li>
          <li>Headless run and compare commands with the paper’s presets</li>
        </ul>
      </description>
    </release>
  </releases>
</component>

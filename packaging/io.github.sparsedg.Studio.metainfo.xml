<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.sparsedg.Studio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>BSD-3-Clause</project_license>
  <name>SparseDG Studio</name>
  <summary>Decompose mesh animations into sparse, localized deformation components</summary>
  <description>
    <p>
      SparseDG Studio turns a mesh animation (a folder of frames with one connectivity) into a
      small set of sparse, localized deformation components that can be recombined into new poses.
      It implements the sparse localized decomposition of deformation gradients (Huang et al. 2014)
      beside plain SPLOCS on vertex displacements (Neumann et al. 2013), so both can be compared.
    </p>
    <p>Features:</p>
    <ul>
      <li>Per-triangle deformation gradients that capture large rotations of limbs and heads</li>
      <li>A component list with weight sliders and a view coloured by each component's magnitude</li>
      <li>Timeline plots of weights and reconstruction error (E_rms, STED)</li>
      <li>The paper's held-out evaluation for both methods, and OBJ export of edited poses</li>
    </ul>
  </description>
  <launchable type="desktop-id">io.github.sparsedg.Studio.desktop</launchable>
  <provides>
    <binary>sparsedg-studio</binary>
    <binary>sparsedg</binary>
  </provides>
  <categories>
    <category>Graphics</category>
    <category>Science</category>
  </categories>
  <url type="homepage">https://github.com/sparsedg/sparsedg</url>
  <developer_name>The SparseDG developers</developer_name>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13">
      <description>
        <p>First release: core library, command-line tool and SparseDG Studio.</p>
      </description>
    </release>
  </releases>
</component>

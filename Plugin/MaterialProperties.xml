<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- Material and equation properties shared by the Phong proxies (@PHONG_MATERIAL_PROPERTIES@). -->
      <DoubleVectorProperty name="Ambient" command="SetAmbient" number_of_elements="1"
        default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Ambient coefficient ka (>= 0). Default: 0.1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Diffuse" command="SetDiffuse" number_of_elements="1"
        default_values="0.7">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Diffuse coefficient kd (>= 0). Default: 0.7.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Specular" command="SetSpecular" number_of_elements="1"
        default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Specular coefficient ks (>= 0); 0 skips all specular work. Default: 0.2.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SpecularPower" command="SetSpecularPower" number_of_elements="1"
        default_values="32">
        <DoubleRangeDomain name="range" min="0" max="256"/>
        <Documentation>Shininess n (>= 0). Default: 32.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AmbientColor" command="SetAmbientColor" number_of_elements="3"
        default_values="1 1 1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Surface ambient colour Ca. Default: white.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DiffuseColor" command="SetDiffuseColor" number_of_elements="3"
        default_values="1 1 1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Surface diffuse colour Cd. Default: white.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SpecularColor" command="SetSpecularColor" number_of_elements="3"
        default_values="1 1 1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Surface specular colour Cs. Default: white.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AmbientLightColor" panel_visibility="advanced" command="SetAmbientLightColor" number_of_elements="3"
        default_values="1 1 1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The ambient light Ia (ignored with VTK Compatible on). Default: white.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SpecularModel" command="SetSpecularModel" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum"><Entry value="0" text="Phong"/><Entry value="1" text="Blinn-Phong"/></EnumerationDomain>
        <Documentation>Phong: max(R.V,0)^n. Blinn-Phong: max(N.H,0)^n. Default: Phong.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="VTKCompatible" label="VTK Compatible" command="SetVTKCompatible" number_of_elements="1"
        default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Evaluate VTK 9.2 OpenGL2's equation (no Ia, headlight shortcut, flipped normals on back faces) to compare with ParaView's own rendering. Default: off.</Documentation>
      </IntVectorProperty>

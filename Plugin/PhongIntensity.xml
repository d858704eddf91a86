<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PhongIntensity" class="vtkPhongIntensityFilter" label="Phong Intensity">
      <Documentation
        short_help="Phong lighting intensities per face (flat) or per point (Gouraud)."
        long_help="Evaluates I = ka Ia Ca + sum over lights of att Ip (kd Cd max(N.L,0) + ks Cs spec) per face or per point, into PhongIntensity (double RGB, unclamped) and PhongColor (unsigned char RGB).">
        The textbook Phong (or Blinn-Phong) equation with directional, positional and spot
        lights (vtkLight semantics), a local or infinite viewer, and a switch to VTK's own
        OpenGL2 equation for comparisons with ParaView's rendering. Colour by PhongColor with
        Map Scalars off to see the result. Changing only lighting reuses the normals and the
        topology. In parallel, Gouraud requests one ghost level so that piece boundaries match
        the serial result; flat shading is piece-invariant.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Polygonal data (polygons and/or triangle strips).</Documentation>
      </InputProperty>
      <IntVectorProperty name="ShadingMode" command="SetShadingMode" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum"><Entry value="0" text="Flat"/><Entry value="1" text="Gouraud"/></EnumerationDomain>
        <Documentation>Flat: one evaluation per face at its centroid with the face normal (arrays on cells). Gouraud: one evaluation per point with its vertex normal (arrays on points). Default: Flat.</Documentation>
      </IntVectorProperty>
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
      <DoubleVectorProperty name="ViewerPosition" command="SetViewerPosition" number_of_elements="3"
        default_values="0 0 1">
        
        <Documentation>Eye position: the viewer of the specular term and the frame of headlights and camera lights. Default: (0, 0, 1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ViewerFocalPoint" command="SetViewerFocalPoint" number_of_elements="3"
        default_values="0 0 0">
        
        <Documentation>Where the eye looks: the view axis for a viewer at infinity and for headlights. Default: (0, 0, 0).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="LocalViewer" command="SetLocalViewer" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Local viewer: V from each point to the eye. Off: viewer at infinity along the view axis (constant V). Default: on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LightSwitch" label="Light On" command="SetLightSwitch" number_of_elements="4" repeat_command="1" use_index="1" number_of_elements_per_command="1"
        default_values="1 0 0 0">
        <IntRangeDomain name="range" min="0" max="1"/>
        <Documentation>On/off of lights 1-4. Default: light 1 on, the others off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LightType" command="SetLightType" number_of_elements="4" repeat_command="1" use_index="1" number_of_elements_per_command="1"
        default_values="1 3 3 3">
        <IntRangeDomain name="range" min="1" max="3"/>
        <Documentation>Light kind (vtkLight): 1 headlight (at the viewer, towards its focal point), 2 camera light (position and focal point relative to the viewer), 3 scene light (world coordinates). Default: 1 3 3 3.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LightPositional" command="SetLightPositional" number_of_elements="4" repeat_command="1" use_index="1" number_of_elements_per_command="1"
        default_values="0 0 0 0">
        <IntRangeDomain name="range" min="0" max="1"/>
        <Documentation>0: directional (parallel rays from position towards focal point, no fall-off). 1: positional (a point light; a spot light when the cone angle is below 90). Default: 0 0 0 0.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LightPosition" command="SetLightPosition" number_of_elements="12" repeat_command="1" use_index="1" number_of_elements_per_command="3"
        default_values="0 0 1 0 0 1 0 0 1 0 0 1">
        
        <Documentation>Position of lights 1-4 (x y z each). Default: (0, 0, 1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LightFocalPoint" command="SetLightFocalPoint" number_of_elements="12" repeat_command="1" use_index="1" number_of_elements_per_command="3"
        default_values="0 0 0 0 0 0 0 0 0 0 0 0">
        
        <Documentation>Focal point of lights 1-4: directional lights shine from position towards it; it is a spot light's axis. Default: (0, 0, 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LightColor" command="SetLightColor" number_of_elements="12" repeat_command="1" use_index="1" number_of_elements_per_command="3"
        default_values="1 1 1 1 1 1 1 1 1 1 1 1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Colour of lights 1-4 (multiplied by the intensity: Ip). Default: white.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LightIntensity" command="SetLightIntensity" number_of_elements="4" repeat_command="1" use_index="1" number_of_elements_per_command="1"
        default_values="1 1 1 1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Intensity of lights 1-4 (>= 0). Default: 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LightAttenuation" panel_visibility="advanced" command="SetLightAttenuation" number_of_elements="12" repeat_command="1" use_index="1" number_of_elements_per_command="3"
        default_values="1 0 0 1 0 0 1 0 0 1 0 0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Fall-off 1/(a0 + a1 d + a2 d^2) of positional lights 1-4 ((0, 0, 1) is the textbook 1/R^2). Default: (1, 0, 0): none.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LightConeAngle" panel_visibility="advanced" command="SetLightConeAngle" number_of_elements="4" repeat_command="1" use_index="1" number_of_elements_per_command="1"
        default_values="30 30 30 30">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Spot half-angle (degrees) of positional lights 1-4; 90 or more: a point light. Default: 30 (vtkLight's).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LightExponent" panel_visibility="advanced" command="SetLightExponent" number_of_elements="4" repeat_command="1" use_index="1" number_of_elements_per_command="1"
        default_values="1 1 1 1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Spot fall-off exponent of lights 1-4: pow(cos, exponent) inside the cone. Default: 1.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="VertexNormalWeighting" panel_visibility="advanced" command="SetVertexNormalWeighting" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum"><Entry value="0" text="Unweighted"/><Entry value="1" text="Area"/><Entry value="2" text="Angle"/></EnumerationDomain>
        <Documentation>Gouraud: how face normals are weighted into vertex normals. Default: Unweighted.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Splitting" panel_visibility="advanced" command="SetSplitting" number_of_elements="1"
        default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Gouraud: duplicate points along creases sharper than the feature angle. Default: off.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FeatureAngle" panel_visibility="advanced" command="SetFeatureAngle" number_of_elements="1"
        default_values="30">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Crease angle in degrees for Splitting. Default: 30.</Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="NumberOfNormalComputations" command="GetNumberOfNormalComputations"
        information_only="1" number_of_elements="1" default_values="0">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Executions that computed normals and topology; lighting-only changes reuse them. Read only.</Documentation>
      </IdTypeVectorProperty>
      <PropertyGroup label="Material">
        <Property name="ShadingMode"/>
        <Property name="Ambient"/>
        <Property name="Diffuse"/>
        <Property name="Specular"/>
        <Property name="SpecularPower"/>
        <Property name="AmbientColor"/>
        <Property name="DiffuseColor"/>
        <Property name="SpecularColor"/>
        <Property name="AmbientLightColor"/>
        <Property name="SpecularModel"/>
      </PropertyGroup>
      <PropertyGroup label="Viewer">
        <Property name="ViewerPosition"/>
        <Property name="ViewerFocalPoint"/>
        <Property name="LocalViewer"/>
        <Property name="VTKCompatible"/>
      </PropertyGroup>
      <PropertyGroup label="Lights">
        <Property name="LightSwitch"/>
        <Property name="LightType"/>
        <Property name="LightPositional"/>
        <Property name="LightPosition"/>
        <Property name="LightFocalPoint"/>
        <Property name="LightColor"/>
        <Property name="LightIntensity"/>
        <Property name="LightAttenuation"/>
        <Property name="LightConeAngle"/>
        <Property name="LightExponent"/>
      </PropertyGroup>
      <PropertyGroup label="Normals">
        <Property name="VertexNormalWeighting"/>
        <Property name="Splitting"/>
        <Property name="FeatureAngle"/>
      </PropertyGroup>
      <PropertyGroup label="Output">
        <Property name="NumberOfNormalComputations"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Phong Shading"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- The four lights (vtkLight semantics), shared by the Phong proxies: substituted into
     their XML at configure time (@PHONG_LIGHT_PROPERTIES@). -->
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
        <DoubleRangeDomain name="range"/>
        <Documentation>Position of lights 1-4 (x y z each). Default: (0, 0, 1).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LightFocalPoint" command="SetLightFocalPoint" number_of_elements="12" repeat_command="1" use_index="1" number_of_elements_per_command="3"
        default_values="0 0 0 0 0 0 0 0 0 0 0 0">
        <DoubleRangeDomain name="range"/>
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
      <IntVectorProperty name="LightShape" label="Light Shape" command="SetLightShape" number_of_elements="4" repeat_command="1" use_index="1" number_of_elements_per_command="1"
        default_values="0 0 0 0">
        <IntRangeDomain name="range" min="0" max="2"/>
        <Documentation>Shape of lights 1-4 (vtkPhongLightShape): 0 point, 1 sphere (radius Light Radius about the position, emitting in every direction), 2 rectangle (corners position +- u +- v with the half-edges u, v of Light Axes, emitting towards u x v only). A shaped light must be positional; it falls off as its solid angle does (1/R^2 far away), so Light Attenuation and Light Cone Angle are not used (a warning says so when set). Far away it equals the point light of the same colour and intensity seen along its axis (a rectangle sends pi Ip in all, a sphere or a point 4 pi Ip). VTK's own rendering ignores shapes. Default: 0 (point) for every light.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LightRadius" label="Light Radius" command="SetLightRadius" number_of_elements="4" repeat_command="1" use_index="1" number_of_elements_per_command="1"
        default_values="0.5 0.5 0.5 0.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Radius of sphere lights 1-4 (Light Shape 1; must be > 0). Kept while a light has another shape. Default: 0.5.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LightAxes" label="Light Axes" command="SetLightAxes" number_of_elements="24" repeat_command="1" use_index="1" number_of_elements_per_command="6"
        default_values="0.5 0 0 0 0.5 0 0.5 0 0 0 0.5 0 0.5 0 0 0 0.5 0 0.5 0 0 0 0.5 0">
        <DoubleRangeDomain name="range"/>
        <Documentation>Half-edges u then v (ux uy uz vx vy vz) of rectangle lights 1-4 (Light Shape 2; finite, not parallel). World vectors for scene lights; for headlights and camera lights, in the viewer's frame (x right, y up, z towards the viewer), turning with it. Kept while a light has another shape. Default: u = (0.5, 0, 0), v = (0, 0.5, 0): a 1 x 1 square facing +z.</Documentation>
      </DoubleVectorProperty>

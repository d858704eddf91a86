<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="views">
    <!-- ParaView's Render View with every property it has (base_proxyname="RenderView"), its
         renderers drawn by the software pass on every rank and composited by ParaView
         (vtkPhongSoftwareRenderView). -->
    <RenderViewProxy name="SoftwarePhongView"
      label="Render View (Software Phong)"
      class="vtkPhongSoftwareRenderView"
      processes="client|renderserver|dataserver"
      base_proxygroup="views"
      base_proxyname="RenderView">
      <Documentation short_help="Render view drawn by PhongShading's software Phong pass.">
        A Render View whose geometry is rasterised on the CPU by PhongShading's software pass
        (flat, true Gouraud, per-pixel Phong or adaptive shading) instead of VTK's OpenGL
        lighting: everything else is ParaView's Render View. In parallel each rank draws its
        own piece and ParaView composites the images. Volumes, image slices and point-Gaussian
        splats are drawn by VTK into the same frame.
      </Documentation>

      <IntVectorProperty name="Shading"
        label="Shading"
        command="SetShading"
        number_of_elements="1"
        default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="From Property"/>
          <Entry value="0" text="Flat"/>
          <Entry value="1" text="Gouraud"/>
          <Entry value="2" text="Phong"/>
          <Entry value="3" text="Adaptive"/>
        </EnumerationDomain>
        <Documentation>
          How every surface is shaded. From Property uses each display's Interpolation (with
          VTK Compatible on, Gouraud is lit per pixel, as VTK's OpenGL2 does); Flat lights each
          face once; Gouraud lights the vertices and interpolates colours (true Gouraud);
          Phong lights every pixel; Adaptive draws a face with Gouraud's colours where a derived
          bound guarantees it is within Adaptive Tolerance of Phong, per pixel elsewhere. The
          default is From Property.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="VTKCompatible"
        label="VTK Compatible"
        command="SetVTKCompatible"
        number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Evaluate VTK 9.2's OpenGL2 lighting equation, so that the image is pixel-comparable
          with ParaView's own Render View; off, the textbook Phong equation. The default is on.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="AdaptiveTolerance"
        label="Adaptive Tolerance"
        command="SetAdaptiveTolerance"
        number_of_elements="1"
        default_values="0.00196078431372549">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shading" value="3"/>
        </Hints>
        <Documentation>
          Adaptive shading's bound on |Gouraud - Phong| per channel, in intensity units (1 is
          full white); 0 draws every face per pixel. The default is 0.5/255.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="CullLights"
        label="Cull Lights"
        command="SetCullLights"
        number_of_elements="1"
        default_values="1"
        panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Leave out of each block of 64 triangles the lights that provably cannot reach it (a
          spot cone that misses it, normals all facing away, a black light): the same image,
          bit for bit, with less work. Off is for measuring what it saves. The default is on.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="CacheMemoryLimit"
        label="Cache Memory Limit"
        command="SetCacheMemoryLimit"
        number_of_elements="1"
        default_values="1024"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          What the pass keeps between renders for data it is not drawing now (per dataset its
          triangulation, float points and normals) may hold at most this many MiB; beyond it
          the least recently drawn go first. What a render draws is always kept, and everything kept
          for a dataset goes when the dataset does. The default is 1024.
        </Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Software Phong">
        <Property name="Shading"/>
        <Property name="VTKCompatible"/>
        <Property name="AdaptiveTolerance"/>
        <Property name="CullLights"/>
        <Property name="CacheMemoryLimit"/>
      </PropertyGroup>
    </RenderViewProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

<ServerManagerConfiguration>
  <!-- The two filters of the TPTDFilters plugin (docs/paraview.md). -->
  <ProxyGroup name="filters">
    <SourceProxy name="TPTDIntervalVolume" class="vtkTPTDIntervalVolume"
        label="TPTD Interval Volume">
      <Documentation short_help="Tetrahedral mesh of alpha &lt;= F &lt;= beta (tptd)."
          long_help="The interval volume of the trilinear field of a point array as one conforming tetrahedral mesh, by topology preserving tetrahedral decomposition.">
        The interval volume {Alpha &lt;= F &lt;= Beta} of the trilinear interpolant of the
        chosen point array, as one conforming mesh of tetrahedra (the same mesh as
        `tptd intervol`). Point data: F; cell data "case": each tet's cell's case code.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
        <Documentation>Image data (a uniform grid) with a one-component point array.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" label="Scalars"
          command="SetInputArrayToProcess" number_of_elements="5" element_types="0 0 0 0 2"
          animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array F whose trilinear interpolant is decomposed.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Scheme" command="SetScheme" number_of_elements="1"
          default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="TPTD"/>
          <Entry value="1" text="CTD"/>
          <Entry value="2" text="STD"/>
          <Entry value="3" text="6-fold"/>
          <Entry value="4" text="5-fold"/>
        </EnumerationDomain>
        <Documentation>The cell decomposition: TPTD (topology preserving, default), CTD (TPTD
          where a cell holds both boundary surfaces, STD elsewhere), STD (topology of one
          isosurface), or the fixed 6-fold / 5-fold splits.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Alpha" label="Alpha" command="SetAlpha"
          number_of_elements="1" default_values="0">
        <ArrayRangeDomain name="range">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
            <Property name="SelectInputScalars" function="ArraySelection"/>
          </RequiredProperties>
        </ArrayRangeDomain>
        <Documentation>Lower bound of the interval (alpha &lt;= F).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Beta" label="Beta" command="SetBeta"
          number_of_elements="1" default_values="1">
        <ArrayRangeDomain name="range" default_mode="max">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
            <Property name="SelectInputScalars" function="ArraySelection"/>
          </RequiredProperties>
        </ArrayRangeDomain>
        <Documentation>Upper bound of the interval (F &lt;= beta), at least Alpha.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Threads" command="SetThreads" number_of_elements="1"
          default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Worker threads, 0 = all cores. The output does not depend on it.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TPTD"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="TPTDIsosurface" class="vtkTPTDIsosurface" label="TPTD Isosurface">
      <Documentation short_help="Isosurface F = w by marching tetrahedra over TPTD (tptd)."
          long_help="The isosurface of the trilinear field of a point array, by marching tetrahedra over a topology preserving tetrahedral decomposition.">
        The triangle surface F = Isovalue (the same surface as `tptd isosurface`), with
        normals towards larger F. Point data: F.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
        <Documentation>Image data (a uniform grid) with a one-component point array.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" label="Scalars"
          command="SetInputArrayToProcess" number_of_elements="5" element_types="0 0 0 0 2"
          animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array F whose trilinear interpolant is decomposed.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Scheme" command="SetScheme" number_of_elements="1"
          default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="TPTD"/>
          <Entry value="1" text="CTD"/>
          <Entry value="2" text="STD"/>
          <Entry value="3" text="6-fold"/>
          <Entry value="4" text="5-fold"/>
        </EnumerationDomain>
        <Documentation>The cell decomposition: TPTD (topology preserving, default), CTD (TPTD
          where a cell holds both boundary surfaces, STD elsewhere), STD (topology of one
          isosurface), or the fixed 6-fold / 5-fold splits.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Iso" label="Isovalue" command="SetIso"
          number_of_elements="1" default_values="0">
        <ArrayRangeDomain name="range">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
            <Property name="SelectInputScalars" function="ArraySelection"/>
          </RequiredProperties>
        </ArrayRangeDomain>
        <Documentation>The isovalue w of the surface F = w.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Threads" command="SetThreads" number_of_elements="1"
          default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Worker threads, 0 = all cores. The output does not depend on it.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TPTD"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

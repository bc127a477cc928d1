<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="CavityRemesh" class="vtkCavityRemeshFilter" label="Cavity Remesh">
      <Documentation short_help="Adapts a tetrahedral mesh to its metric."
                     long_help="The cavity-based anisotropic remesher of Loseille, Menier, Alauzet (IMR 2015, section 3).">
        Adapts the mesh to its metric point array by edge splits (anisotropic Delaunay
        insertion), edge collapses, edge and face swaps and point smoothing, each a
        reconnection of a cavity checked with exact orientation predicates. Surface and
        volume are adapted in the same passes: points of a planar patch stay on it, ridge
        points (on a fold of the surface, or a change of the triangles' ref) move
        along their ridge, corners never move: the surface never leaves its input facets. Triangles with a negative ref (-1: the constrained faces
        written by Interface Extraction; -2: the cuts of Parallel Adapt) and their points are left untouched. Under MPI each
        rank adapts its piece; faces between pieces are frozen. With Remesh Each Part,
        each part of a partition cell array (from Mesh Partition) is remeshed on its own,
        Number Of Threads parts at a time, with the faces between parts frozen. New points take the
        log-Euclidean interpolation of the input metric; the other point arrays are
        interpolated linearly onto the new mesh.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
        <InputArrayDomain name="input_cell_array" attribute_type="cell" number_of_components="1" optional="1"/>
        <Documentation>A tetrahedral mesh (tets, optional surface triangles) with a metric point array.</Documentation>
      </InputProperty>
      <StringVectorProperty name="Metric" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values="0;0;0;0;metric" default_values_delimiter=";">
        <ArrayListDomain name="array_list" attribute_type="Tensors" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The metric point array (6, 9 or 1 components).</Documentation>
        <Hints>
          <NoDefault/>
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="RemeshEachPart" command="SetRemeshEachPart" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Remesh each part of the partition cell array on its own, the faces between parts frozen (their points, edges and faces kept), and give the output that array. Off: each process's piece is remeshed as one.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="Partition" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values="1;0;0;1;partition" default_values_delimiter=";">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_cell_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The cell array of parts (integers >= 0) that Remesh Each Part uses.</Documentation>
        <Hints>
          <NoDefault/>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RemeshEachPart" value="1"/>
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>Parts remeshed at once with Remesh Each Part (0: one per core). Each part's mesh is the same whatever the number.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RemeshEachPart" value="1"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="Hmin" command="SetHmin" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Smallest size asked of the metric (eigenvalues clipped; 0 = no bound), as Mmg's -hmin.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Hmax" command="SetHmax" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Largest size asked of the metric (0 = no bound), as Mmg's -hmax.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Gradation" command="SetGradation" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Largest size growth per unit metric length along an edge, as Mmg's -hgrad (any value up to 1 = no gradation).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RidgeAngle" command="SetRidgeAngle" number_of_elements="1" default_values="45">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Dihedral angle (degrees) above which a surface edge is a ridge. Until curved surfaces are supported, an edge between two triangles that are not coplanar (to the rounding of their coordinates) is a ridge whatever its angle, so that the surface never leaves its input facets: the angle then changes nothing, except values near 0, which also make ridges of folds at the rounding level.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfPasses" command="SetNumberOfPasses" number_of_elements="1" default_values="12">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Most passes of split, collapse, swap and smoothing (the remesher stops earlier once the topology settles).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Insert" command="SetInsert" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Split edges longer than sqrt(2) in the metric.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Collapse" command="SetCollapse" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Collapse edges shorter than 1/sqrt(2) in the metric.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Swap" command="SetSwap" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Edge and face swaps that raise the worst quality.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Smooth" command="SetSmooth" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Move points where their edges are nearest unit length, when the worst quality improves.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FreezeSurface" command="SetFreezeSurface" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Keep every surface point and triangle as it is (adapt the volume only).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Verbosity" command="SetVerbosity" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="3"/>
        <Documentation>1: print the operation counts of each pass; 3: also why each refused split was refused.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Mesh Adaptation"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

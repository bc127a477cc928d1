<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ParallelAdapt" class="vtkParallelAdaptFilter" label="Parallel Adapt">
      <Documentation short_help="Adapts a large mesh in parallel, streaming finished parts to a .pvtu."
                     long_help="The coarse-grained loop of Loseille, Menier, Alauzet (IMR 2015): partition, remesh, interface, until done.">
        Level 1 partitions the mesh by Hilbert order into ranks x Threads Per Rank parts of
        equal metric work and remeshes them at once with the faces between parts frozen. The
        tets no cut touches are written at once as .vtu pieces and leave memory; the tets
        around the cuts (the balls of their vertices, enlarged by the cavities of the next
        operations) form the next level's domain, which is partitioned again (BFS with
        restart rooted in Hilbert order) into fewer parts, until nothing is left. The .pvtu
        is written last, once every piece is on disk; the pieces repeat their shared points
        (same global id, same coordinates): apply Clean to Grid to see one conforming mesh.
        The second output is one row per level.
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
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <FileListDomain name="files"/>
        <Documentation>The output .pvtu; its pieces go to the directory of the same name beside it.</Documentation>
        <Hints>
          <FileChooser extensions="pvtu" file_description="Parallel VTK unstructured grid"/>
          <AcceptAnyFile/>
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="Overwrite" command="SetOverwrite" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Replace an existing .pvtu and the pieces of its directory (other files there are left alone).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ThreadsPerRank" command="SetThreadsPerRank" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="1024"/>
        <Documentation>Parts remeshed at once on each rank, in threads (level 1 has ranks x threads parts, or a multiple with MaximumTetsPerPart). Each rank needs as many cores: Open MPI binds a rank to one core by default for one or two ranks (start mpiexec with --bind-to none); the filter warns when its CPU affinity has fewer cores.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumTetsPerPart" command="SetMinimumTetsPerPart" number_of_elements="1" default_values="100000">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Fewest output tets (estimated from the metric) per part from level 2 on: the parts shrink in number with the work.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumTetsPerPart" command="SetMaximumTetsPerPart" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Most output tets per part at level 1, on average (estimated from the metric); 0 for no bound (one part per core). With a bound, level 1 has a multiple of ranks x threads parts, remeshed one after another on each core, each written and released before the next: the part a rank holds then follows the bound, not the size of the output (its interfaces, and the interface gathered on rank 0, still grow with it). Later levels go back to one part per core as soon as the bound allows.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumNumberOfLevels" command="SetMaximumNumberOfLevels" number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1" max="127"/>
        <Documentation>Most levels; the last one is remeshed as a single part.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CavityCorrection" command="SetCavityCorrection" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Enlarge each interface by the balls of its too-short edges and the Delaunay cavities of the midpoints of its too-long ones (paper section 3.4).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="InterfaceLayers" command="SetInterfaceLayers" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="1" max="4"/>
        <Documentation>Layers of tets in each next interface: 1 is the paper's (the balls of the cut's vertices); each more adds the tets sharing a point with it. Default 2: gives the next level more room beside the frozen faces. On 1 M-tet loops 2 layers matched the serial remesher's unit edges where 1 lost 0.5-1 point and had a worst tet half as good, for 8-20 % more time.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputMesh" command="SetOutputMesh" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Read the pieces back as the filter's output. Turn off for meshes too large to hold: the .pvtu is the result.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SingleFile" command="SetSingleFile" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Also gather the pieces into one .vtu beside the .pvtu (same stem), points merged by global id. Rank 0 then holds the whole mesh: for outputs that fit one node. An existing .vtu of that name needs Overwrite.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Hmin" command="SetHmin" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Smallest size asked of the metric (0 = no bound), as Mmg's -hmin.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Hmax" command="SetHmax" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Largest size asked of the metric (0 = no bound), as Mmg's -hmax.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Gradation" command="SetGradation" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Largest size growth per unit metric length, as Mmg's -hgrad (any value up to 1 = none).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RidgeAngle" command="SetRidgeAngle" number_of_elements="1" default_values="45">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Dihedral angle (degrees) above which a surface edge is a ridge. Until curved surfaces are supported, an edge between two triangles that are not coplanar (to the rounding of their coordinates) is a ridge whatever its angle, so that the surface never leaves its input facets: the angle then changes nothing, except values near 0, which also make ridges of folds at the rounding level.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfPasses" command="SetNumberOfPasses" number_of_elements="1" default_values="12">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Most remeshing passes per part.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Verbosity" command="SetVerbosity" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="1"/>
        <Documentation>1: one line per level on standard output (rank 0); 0: none.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Levels" index="1"/>
      <Hints>
        <ShowInMenu category="Mesh Adaptation"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

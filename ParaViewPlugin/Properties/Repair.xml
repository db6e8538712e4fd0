      <IntVectorProperty name="Repair"
                         command="SetRepair"
                         number_of_elements="1"
                         default_values="@Repair@">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Off" />
          <Entry value="1" text="Fill Holes" />
          <Entry value="2" text="Wrap" />
          <Entry value="3" text="Auto" />
        </EnumerationDomain>
        <Documentation>
          Repairs a mesh that is not made of closed, finely sampled parts. Fill Holes closes the
          boundary loops small against their part with refined, relaxed patches; Wrap replaces
          the mesh with a watertight proxy of the union of its parts (a voxel volume whose
          resolution follows the parts' thickness, contoured and smoothed: touching parts fuse,
          parts apart stay apart); Auto wraps a mesh whose parts touch or overlap
          or that has non-manifold edges, else fills its holes and refines its low-poly parts,
          and leaves a mesh of closed, fine parts as it is (Auto is the skeleton's default, Off the
          Mesh Preparation filter's). The Repair field data says what was done.
        </Documentation>
      </IntVectorProperty>

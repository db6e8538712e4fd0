      <IntVectorProperty name="GeodesicMethod"
                         command="SetGeodesicMethod"
                         number_of_elements="1"
                         default_values="@GeodesicMethod@">
<?include GeodesicMethodDomain.xml?>
        <Documentation>
          How geodesic distances are computed in every stage. Heat (default) is fast and the most
          pose-invariant; Exact is exact on the polyhedral surface but several times slower;
          Dijkstra follows edges and depends on the triangulation.
        </Documentation>
      </IntVectorProperty>

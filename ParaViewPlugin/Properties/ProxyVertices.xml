      <IntVectorProperty name="ProxyVertices"
                         command="SetProxyVertices"
                         number_of_elements="1"
                         default_values="@ProxyVertices@"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="@ProxyVerticesMinValue@" max="@ProxyVerticesMaxValue@" />
        <Documentation>
          The working size: a component with more vertices than this is segmented (geodesics,
          embedding, feature points, core and branches) on a simplification of about this many
          vertices, and the segmentation carried onto the component, whose node rings and
          skeleton are computed at full resolution. 0 never simplifies. A simplification that is
          not one closed manifold surface of the component's genus is not used (with a
          warning).
        </Documentation>
      </IntVectorProperty>

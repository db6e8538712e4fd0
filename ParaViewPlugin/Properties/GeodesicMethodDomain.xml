        <EnumerationDomain name="enum">
          <Entry value="0" text="Dijkstra" />
          <Entry value="1" text="Heat" />
          <Entry value="2" text="Exact" />
          <Entry value="3" text="Fast Marching" />
        </EnumerationDomain>
